// Shared helpers of the demodulator tests: run a bank over frames and
// collect its windows; build a bank configuration from frequencies.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/window_result.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::test_support {

inline demod::BankConfig MakeBankConfig(const std::vector<double>& frequencies_hz, double fs,
                                        uint32_t window) {
  demod::BankConfig c;
  c.window_samples = window;
  c.num_emitters = static_cast<uint8_t>(frequencies_hz.size());
  for (size_t k = 0; k < frequencies_hz.size(); ++k) {
    c.emitter[k].id = static_cast<uint16_t>(k + 1);
    c.emitter[k].frequency_word = nco::FrequencyWord(frequencies_hz[k], fs);
  }
  return c;
}

template <class Bank>
std::vector<demod::WindowResult> RunBank(Bank& bank, const std::vector<AdcFrame>& frames,
                                         size_t block = 1000) {
  std::vector<demod::WindowResult> out;
  for (size_t i = 0; i < frames.size(); i += block) {
    const size_t n = std::min(block, frames.size() - i);
    bank.Process(frames.data() + i, n, [&](const demod::WindowResult& r) { out.push_back(r); });
  }
  return out;
}

// The bank's own |Z| as an amplitude in LSB (full precision, not Q8).
inline double AmplitudeOf(const demod::ChannelIq& z, uint32_t n, uint32_t scale) {
  return 2.0 * std::hypot(static_cast<double>(z.i), static_cast<double>(z.q)) / (double(n) * scale);
}

}  // namespace vlp::test_support
