#include "vlp/sim/emitter.h"

#include <algorithm>
#include <cmath>

#include "vlp/cdma/bpsk.h"
#include "vlp/common/error.h"

namespace vlp::sim {

EmitterWaveform::EmitterWaveform(const Emitter& e, uint64_t seed)
    : e_(e), jitter_(seed, Mix64(0x6A177E5ull + static_cast<uint64_t>(e.id))) {
  if (e.modulation == Modulation::kKasami) {
    const auto set = cdma::KasamiSmallSet(e.kasami_bits);
    if (e.kasami_index < 0 || e.kasami_index >= static_cast<int>(set.size())) {
      throw vlp::Error("emitter " + std::to_string(e.id),
                       "kasami_index out of range 0.." + std::to_string(set.size() - 1));
    }
    chips_ = set[static_cast<size_t>(e.kasami_index)];
  }
}

double EmitterWaveform::Value(double t_s, uint64_t index) const {
  double t = t_s * (1.0 + e_.clock_ppm * 1e-6) + e_.delay_s;
  if (e_.jitter_rms_s > 0.0) t += e_.jitter_rms_s * jitter_(index);
  if (e_.modulation == Modulation::kKasami) return cdma::BpskValue(chips_, e_.frequency_hz, t);
  // Cycles of f t' and of the drift's d t'^2 / 2 reduced apart, so that the
  // phase keeps its precision over long captures.
  double cycles = std::fmod(e_.frequency_hz * t, 1.0);
  if (e_.drift_hz_per_s != 0.0) cycles += std::fmod(0.5 * e_.drift_hz_per_s * t * t, 1.0);
  const double phase = 2.0 * M_PI * cycles;
  double w = std::sin(phase);
  for (const auto& h : e_.harmonics) w += h.relative_amplitude * std::sin(h.order * phase);
  return w;
}

double EmitterWaveform::FrequencyHz(double t_s) const {
  const double clock = 1.0 + e_.clock_ppm * 1e-6;
  const double t = t_s * clock + e_.delay_s;
  return (e_.frequency_hz + e_.drift_hz_per_s * t) * clock;
}

}  // namespace vlp::sim
