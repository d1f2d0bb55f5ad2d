#include "vlp/dsp/host_window.h"

#include <cmath>

#include "vlp/impact/detection.h"
#include "vlp/reference/impact_reference.h"

namespace vlp::dsp {

HostWindow StartHostWindow(const HostBankConfig& config, uint64_t window_index) {
  HostWindow w;
  w.window_index = window_index;
  w.first_sample = window_index * config.window_samples;
  w.window_samples = config.window_samples;
  w.num_emitters = config.emitters.size();
  for (size_t k = 0; k < w.num_emitters; ++k) w.emitter[k].id = config.emitters[k].id;
  return w;
}

HostMeasurement MeasureEmitter(const HostWindow& w, size_t k, double length_x_mm, double length_y_mm,
                               double noise_multiple) {
  HostMeasurement m;
  const double* i = w.emitter[k].current;
  const double sum = i[kX1] + i[kX2] + i[kY1] + i[kY2];
  if (sum > 0 && std::isfinite(sum)) {
    m.valid = true;
    const reference::ImpactMm p = reference::ImpactFromCurrents(i, length_x_mm, length_y_mm);
    m.x_mm = p.x_mm;
    m.y_mm = p.y_mm;
    m.off_psd = std::fabs(p.x_mm) > length_x_mm / 2 || std::fabs(p.y_mm) > length_y_mm / 2;
  }
  auto tone_power = [&](size_t j) {
    double p = 0;
    for (double a : w.emitter[j].channel_amplitude) p += a * a / 2;
    return p;
  };
  double variance = 0, tones = 0;
  for (double v : w.channel_variance) variance += v;
  for (size_t j = 0; j < w.num_emitters; ++j) tones += tone_power(j);
  // Same floor as the core: the ADC's quantisation noise, 1/12 LSB^2 per channel.
  const double noise = std::fmax(variance - tones, kChannels / 12.0);
  const double signal = tone_power(k);
  m.snr_db = signal > 0 ? 10 * std::log10(signal / noise) : -99.99;
  const double gain = w.emitter[k].detection_gain;
  if (noise_multiple > 0 && gain > 0 && w.window_samples >= 2) {
    // The core's model and floors (impact/detection.h): the residual over what
    // the mean and the K tone estimates remove of white noise, floored at 1e-3
    // of the tones' power and at the quantisation noise.
    double removed = 1.0 / w.window_samples;
    for (size_t j = 0; j < w.num_emitters; ++j) removed += 2 * w.emitter[j].detection_gain;
    double white = (variance - tones) / std::fmax(1 - removed, 0.125);
    if (!(white >= impact::kNoiseFloorOfTones * tones)) white = impact::kNoiseFloorOfTones * tones;
    white = std::fmax(white, kChannels / 12.0);
    const double multiple = std::fmax(noise_multiple, impact::kBelowNoiseMultipleQ16 / 65536.0);
    m.detection_threshold = std::sqrt(2 * white * gain * multiple);
  }
  return m;
}

void WindowStatistics::Add(const AdcFrame& f, int16_t clip_low, int16_t clip_high) {
  for (size_t c = 0; c < kChannels; ++c) {
    const double x = f.ch[c];
    sum_[c] += x;
    sum_sq_[c] += x * x;
    clipped_ += (f.ch[c] <= clip_low) | (f.ch[c] >= clip_high);
  }
}

void WindowStatistics::Finish(uint32_t n, HostWindow* w) {
  for (size_t c = 0; c < kChannels; ++c) {
    const double mean = sum_[c] / n;
    w->channel_variance[c] = sum_sq_[c] / n - mean * mean;
    sum_[c] = sum_sq_[c] = 0;
  }
  w->clipped_samples = clipped_;
  clipped_ = 0;
}

}  // namespace vlp::dsp
