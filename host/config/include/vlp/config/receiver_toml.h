// receiver.toml <-> vlp::config::ReceiverParams (docs/receiver-toml.md): the
// one reader (vlp/common/toml_reader.h, strict) and the one writer.
//
// The file is in mm, Hz and dB; the params are integers. Conversions:
//   sample_rate_hz  whole Hz, else refused        frequency_hz  whole mHz, else refused
//   window_taper    nearest permille               length_*_mm   nearest nm
//   min_snr_db      nearest centi-dB               min_amplitude_lsb  nearest 1/256 LSB
//   detection_pfa   nearest 1e-15
// (nearest: halves away from zero). The writer prints every value exactly
// (decimal of the integer unit), so reading what it wrote gives the same params.
#pragma once

#include <ostream>
#include <string>

#include "vlp/common/toml_reader.h"
#include "vlp/config/receiver_params.h"

namespace vlp::config {

struct ReceiverToml {
  std::string path;  // for error messages
  ReceiverParams params;
  bool sample_rate_given = false;  // absent: the capture's rate (params has the default)
};

// Reads and checks every key (types, ranges, conversions, unknown keys); the
// capture-dependent checks are CheckParams' (after the rate is known).
ReceiverToml ReadReceiverToml(const TomlDocument& doc);
ReceiverToml ParseReceiverToml(const std::string& text, const std::string& name);
ReceiverToml LoadReceiverToml(const std::string& path);

// vlp::Error(file, ...) if Validate(p) refuses p, with the numbers involved.
void CheckParams(const ReceiverParams& p, const std::string& file);

// The canonical receiver.toml of p (every key that is not at its default;
// sample_rate_hz, window, method, taper, estimator, psd and emitters always).
std::string ReceiverTomlText(const ReceiverParams& p);

// The canonical config words of p (config_words.h), as a string.
std::string ReceiverWordsText(const ReceiverParams& p);

// Config words -> params (vlp::Error(name, ...) on a bad word); not validated.
ReceiverParams ParseReceiverWordsText(const std::string& words, const std::string& name);

}  // namespace vlp::config
