// FFT discrimination (paper Section 3.1.2): per window of N samples and per
// channel one real FFT (FFTW, double); each emitter reads bin
// k = round(f N / fs) (eq. (4)). A frequency between bins is read at the
// nearest bin: the scalloping loss (up to 36 % at half a bin) is common to
// the four channels, so the impact point's ratios keep it out; off_bin()
// reports how far off each emitter is so that the caller can warn.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include "vlp/dsp/host_window.h"

namespace vlp::dsp {

class FftBank {
 public:
  explicit FftBank(const HostBankConfig& config);
  ~FftBank();
  FftBank(const FftBank&) = delete;
  FftBank& operator=(const FftBank&) = delete;

  // Consumes n frames; sink at each window end (a partial window is kept).
  void Process(const AdcFrame* frames, size_t n, const HostWindowSink& sink);

  size_t bin(size_t k) const { return bins_[k]; }
  double off_bin(size_t k) const { return off_bin_[k]; }  // bins, |.| <= 0.5

 private:
  void EmitWindow(const HostWindowSink& sink);

  HostBankConfig config_;
  std::vector<size_t> bins_;
  std::vector<double> off_bin_;
  double* input_[kChannels] = {};
  void* spectrum_ = nullptr;  // fftw_complex[N/2+1]
  void* plan_ = nullptr;      // fftw_plan
  uint32_t position_ = 0;
  uint64_t next_window_ = 0;
  WindowStatistics stats_;
};

}  // namespace vlp::dsp
