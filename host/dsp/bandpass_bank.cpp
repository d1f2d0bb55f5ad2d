#include "vlp/dsp/bandpass_bank.h"

#include <algorithm>
#include <cmath>

namespace vlp::dsp {

Biquad DesignBandPass(double f_hz, double bandwidth_hz, double fs_hz) {
  const double w0 = 2 * M_PI * f_hz / fs_hz;
  const double q = f_hz / bandwidth_hz;
  const double alpha = std::sin(w0) / (2 * q);
  const double a0 = 1 + alpha;
  Biquad b;
  b.b0 = alpha / a0;
  b.b1 = 0;
  b.b2 = -alpha / a0;
  b.a1 = -2 * std::cos(w0) / a0;
  b.a2 = (1 - alpha) / a0;
  return b;
}

BandPassBank::BandPassBank(const HostBankConfig& config) : config_(config) {
  const size_t k_count = config_.emitters.size();
  const double resolution = config_.sample_rate_hz / config_.window_samples;
  for (size_t k = 0; k < k_count; ++k) {
    const double f = config_.emitters[k].frequency_hz;
    double b = std::min(4 * resolution, f / 4);
    for (size_t j = 0; j < k_count; ++j)
      if (j != k) b = std::min(b, std::fabs(config_.emitters[j].frequency_hz - f) / 4);
    bandwidth_.push_back(b);
    filter_.push_back(DesignBandPass(f, b, config_.sample_rate_hz));
  }
  state_.assign(k_count * kChannels * 2, State{});
  sum_sq_.assign(k_count * kChannels, 0);
  sum_cross_.assign(k_count * kChannels, 0);
  sum_total_sq_.assign(k_count, 0);
}

void BandPassBank::Process(const AdcFrame* frames, size_t n, const HostWindowSink& sink) {
  const size_t k_count = config_.emitters.size();
  if (!started_ && n > 0) {
    // Steady state of a constant input u (output 0): s2 = b2 u, s1 = (b1 + b2) u.
    for (size_t k = 0; k < k_count; ++k)
      for (size_t c = 0; c < kChannels; ++c) {
        const double u = frames[0].ch[c];
        state_[(k * kChannels + c) * 2] = {(filter_[k].b1 + filter_[k].b2) * u, filter_[k].b2 * u};
      }
    started_ = true;
  }
  for (size_t t = 0; t < n; ++t) {
    const AdcFrame& f = frames[t];
    for (size_t k = 0; k < k_count; ++k) {
      const Biquad& b = filter_[k];
      double y[kChannels];
      double total = 0;
      for (size_t c = 0; c < kChannels; ++c) {
        double v = f.ch[c];
        for (size_t s = 0; s < 2; ++s) {  // transposed direct form II
          State& st = state_[(k * kChannels + c) * 2 + s];
          const double out = b.b0 * v + st.s1;
          st.s1 = b.b1 * v - b.a1 * out + st.s2;
          st.s2 = b.b2 * v - b.a2 * out;
          v = out;
        }
        y[c] = v;
        total += v;
      }
      for (size_t c = 0; c < kChannels; ++c) {
        sum_sq_[k * kChannels + c] += y[c] * y[c];
        sum_cross_[k * kChannels + c] += y[c] * total;
      }
      sum_total_sq_[k] += total * total;
    }
    stats_.Add(f, config_.clip_low, config_.clip_high);
    if (++position_ == config_.window_samples) EmitWindow(sink);
  }
}

void BandPassBank::EmitWindow(const HostWindowSink& sink) {
  const uint32_t n = config_.window_samples;
  HostWindow w = StartHostWindow(config_, next_window_);
  for (size_t k = 0; k < w.num_emitters; ++k) {
    HostEmitterWindow& e = w.emitter[k];
    for (size_t c = 0; c < kChannels; ++c) {
      const double ms = sum_sq_[k * kChannels + c] / n;
      e.channel_amplitude[c] = std::sqrt(2 * ms);  // peak = sqrt(2) RMS
      e.current[c] = config_.estimator == impact::Estimator::kCoherent ? sum_cross_[k * kChannels + c] / n
                                                                       : std::sqrt(ms);
      sum_sq_[k * kChannels + c] = sum_cross_[k * kChannels + c] = 0;
    }
    e.amplitude = std::sqrt(2 * sum_total_sq_[k] / n);
    sum_total_sq_[k] = 0;
  }
  stats_.Finish(n, &w);
  sink(w);
  position_ = 0;
  ++next_window_;
}

}  // namespace vlp::dsp
