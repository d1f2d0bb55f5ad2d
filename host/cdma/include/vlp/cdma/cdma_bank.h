// CDMA discrimination for `vlp replay` (multiple-access paper, Section 3.2):
// per window of N samples the four anode channels (DC removed) are
// correlated with every emitter's Kasami BPSK waveform over that window
// (FFT correlation, eq. 14) and cleaned by parallel interference
// cancellation (eqs. 15-16, CdmaReceiver). The least-squares amplitude of
// code j on channel c at the common delay is that emitter's current on the
// anode; the window goes out as a dsp::HostWindow, like the fft/bpf banks'.
//
// The reference is the transmitter's waveform (host/sim, emitter.h) on the
// receiver's clock: chip rate = carrier = the emitter's frequency_hz, code
// phase 0 at sample 0 of the capture. The correlation's delay search absorbs
// a lag of a few samples (the PSD's response); the PSD's gain is common to
// the four anodes and drops out of eqs. (1)-(2).
#pragma once

#include <cstdint>
#include <vector>

#include "vlp/cdma/kasami.h"
#include "vlp/dsp/host_window.h"

namespace vlp::cdma {

struct CdmaCodes {
  int kasami_bits = 10;
  std::vector<uint16_t> kasami_index;  // per emitter, in HostBankConfig order
};

class CdmaBank {
 public:
  // Rounds of PIC after the first despreading: one removes most of the other
  // codes' leakage (tests/host/cdma/pic_test: over 10x), a second is cheap.
  static constexpr int kPicIterations = 2;

  // Throws vlp::Error for bits outside the small sets or an index beyond one.
  CdmaBank(const dsp::HostBankConfig& config, const CdmaCodes& codes);

  // Consumes n frames; sink at each window end (a partial window is kept).
  void Process(const AdcFrame* frames, size_t n, const dsp::HostWindowSink& sink);

 private:
  void EmitWindow(const dsp::HostWindowSink& sink);
  // Emitter k's code over the window from first_sample, delayed (samples), DC removed.
  std::vector<double> Reference(size_t k, uint64_t first_sample, double delay_samples) const;
  // Sum over the four channels of <channel, reference>.
  double Correlation(const std::vector<double>& reference) const;

  dsp::HostBankConfig config_;
  std::vector<Chips> chips_;  // per emitter
  std::vector<std::vector<double>> channels_;  // kChannels x N
  uint32_t position_ = 0;
  uint64_t next_window_ = 0;
  dsp::WindowStatistics stats_;
};

}  // namespace vlp::cdma
