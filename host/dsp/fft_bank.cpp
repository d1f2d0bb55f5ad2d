#include "vlp/dsp/fft_bank.h"

#include <cmath>
#include <fftw3.h>

#include "vlp/common/error.h"

namespace vlp::dsp {

FftBank::FftBank(const HostBankConfig& config) : config_(config) {
  const uint32_t n = config_.window_samples;
  for (const HostEmitter& e : config_.emitters) {
    const double k = e.frequency_hz * n / config_.sample_rate_hz;
    double nearest = std::round(k);
    if (nearest < 1) nearest = 1;
    if (nearest > n / 2) nearest = n / 2;
    bins_.push_back(static_cast<size_t>(nearest));
    off_bin_.push_back(k - nearest);
  }
  for (auto& p : input_) p = fftw_alloc_real(n);
  spectrum_ = fftw_alloc_complex(n / 2 + 1);
  // FFTW_ESTIMATE: planning is instant; the same plan runs on all four
  // channel buffers (all fftw_malloc'd, so equally aligned).
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), input_[0], static_cast<fftw_complex*>(spectrum_),
                               FFTW_ESTIMATE);
  if (!plan_) throw Error("fft", "FFTW could not plan a transform of " + std::to_string(n) + " samples");
}

FftBank::~FftBank() {
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(spectrum_);
  for (auto& p : input_) fftw_free(p);
}

void FftBank::Process(const AdcFrame* frames, size_t n, const HostWindowSink& sink) {
  for (size_t t = 0; t < n; ++t) {
    const AdcFrame& f = frames[t];
    for (size_t c = 0; c < kChannels; ++c) input_[c][position_] = f.ch[c];
    stats_.Add(f, config_.clip_low, config_.clip_high);
    if (++position_ == config_.window_samples) EmitWindow(sink);
  }
}

void FftBank::EmitWindow(const HostWindowSink& sink) {
  const uint32_t n = config_.window_samples;
  HostWindow w = StartHostWindow(config_, next_window_);
  std::complex<double> z[demod::kMaxEmitters][kChannels];
  auto* spectrum = static_cast<fftw_complex*>(spectrum_);
  for (size_t c = 0; c < kChannels; ++c) {
    fftw_execute_dft_r2c(static_cast<fftw_plan>(plan_), input_[c], spectrum);
    for (size_t k = 0; k < w.num_emitters; ++k) z[k][c] = {spectrum[bins_[k]][0], spectrum[bins_[k]][1]};
  }
  for (size_t k = 0; k < w.num_emitters; ++k) {
    HostEmitterWindow& e = w.emitter[k];
    // A tone A cos(.) gives |X_k| = A N / 2 (A N at the Nyquist bin).
    const double scale = bins_[k] == n / 2 && n % 2 == 0 ? 1.0 / n : 2.0 / n;
    std::complex<double> total = 0;
    for (size_t c = 0; c < kChannels; ++c) total += z[k][c];
    for (size_t c = 0; c < kChannels; ++c) {
      e.channel_amplitude[c] = std::abs(z[k][c]) * scale;
      e.current[c] = config_.estimator == impact::Estimator::kCoherent
                         ? (z[k][c] * std::conj(total)).real()
                         : std::abs(z[k][c]);
    }
    e.amplitude = std::abs(total) * scale;
    // A rectangular window: G = 1/N, where the bin is complex (not at Nyquist).
    e.detection_gain = bins_[k] == n / 2 && n % 2 == 0 ? 0.0 : 1.0 / n;
  }
  stats_.Finish(n, &w);
  sink(w);
  position_ = 0;
  ++next_window_;
}

}  // namespace vlp::dsp
