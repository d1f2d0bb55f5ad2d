// The receiver's signal chain after acquisition: a demodulator bank (IQ or
// Goertzel) -> impact point, amplitude, SNR and flags per emitter and window.
// The firmware's main loop and `vlp replay` both run exactly this.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/amplitude.h"
#include "vlp/demod/bank_config.h"
#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/impact/detection.h"
#include "vlp/impact/impact_point.h"
#include "vlp/impact/interference.h"
#include "vlp/impact/snr_estimate.h"
#include "vlp/receiver/measurement.h"
#include "vlp/ring/sample_ring.h"

namespace vlp {

struct ReceiverConfig {
  demod::BankConfig bank{};
  int32_t half_length_x_nm = 4500000;  // Lx / 2 (9 mm PSD)
  int32_t half_length_y_nm = 4500000;
  impact::Estimator estimator = impact::Estimator::kCoherent;
  uint32_t min_amplitude_q8 = 0;       // below: kFlagLowSignal
  int16_t min_snr_cb = -9999;          // below: kFlagLowSignal
  // -2 ln P_fa, Q16 (impact/detection.h); below the threshold: kFlagNotDetected; 0: off.
  uint32_t detection_multiple_q16 = impact::NoiseMultipleQ16(impact::kDefaultPfaUnits);
  bool interference_test = true;  // kFlagInterference (impact/interference.h), at the detection P_fa
};

// Turns one bank window into a measurement; `interference` from
// ComputeInterferenceTables (disabled tables: no test).
inline Measurement MakeMeasurement(const demod::WindowResult& r, const ReceiverConfig& cfg,
                                   const impact::InterferenceTables& interference, uint32_t overruns_total) {
  Measurement m;
  m.window_index = r.window_index;
  m.first_sample = r.first_sample;
  m.window_samples = r.window_samples;
  m.missing_samples = r.missing_samples;
  m.clipped_samples = r.clipped_samples;
  m.overruns_total = overruns_total;
  m.num_emitters = r.num_emitters;
  uint16_t window_flags = 0;
  if (r.clipped_samples > 0) window_flags |= kFlagClipped;
  if (r.missing_samples > 0) window_flags |= kFlagOverrun;
  const impact::WindowNoise noise = impact::EstimateWindowNoise(r);
  const double amplitude_factor = demod::AmplitudeQ8Factor(r.weight_sum_q15, r.reference_scale);
  const uint32_t detection_q8 = impact::DetectionThresholdQ8(r, noise, cfg.detection_multiple_q16);
  for (size_t k = 0; k < r.num_emitters; ++k) {
    const demod::EmitterIq& e = r.emitter[k];
    EmitterMeasurement& out = m.emitter[k];
    out.id = e.id;
    for (size_t c = 0; c < kChannels; ++c) out.channel_amplitude_q8[c] = e.amplitude_q8[c];
    const impact::ImpactPoint p =
        impact::ImpactFromIq(e, cfg.estimator, cfg.half_length_x_nm, cfg.half_length_y_nm);
    out.x_nm = p.x_nm;
    out.y_nm = p.y_nm;
    demod::ChannelIq total;
    for (const auto& z : e.channel) {
      total.i += z.i;
      total.q += z.q;
    }
    out.amplitude_q8 = demod::AmplitudeQ8(total, amplitude_factor);
    out.snr_cb = impact::SnrCentiDb(noise, k);
    uint16_t flags = window_flags;
    if (!p.valid) flags |= kFlagInvalid;
    if (p.off_psd) flags |= kFlagOffPsd;
    if (out.amplitude_q8 < cfg.min_amplitude_q8 || out.snr_cb < cfg.min_snr_cb)
      flags |= kFlagLowSignal;
    if (out.amplitude_q8 < detection_q8) flags |= kFlagNotDetected;
    out.flags = flags;
  }
  if (interference.enabled && noise.valid && impact::HasHalves(r)) {
    bool detected[demod::kMaxEmitters] = {};
    for (size_t k = 0; k < r.num_emitters; ++k) detected[k] = !(m.emitter[k].flags & kFlagNotDetected);
    const impact::HalvesDisagreement d = impact::MeasureHalvesDisagreement(r, interference, noise.means, detected);
    for (size_t k = 0; k < r.num_emitters; ++k)
      if (impact::Interfered(d, interference, detected, r.num_emitters, k)) m.emitter[k].flags |= kFlagInterference;
  }
  return m;
}

// Bank is demod::IqDemodulatorBank or demod::GoertzelBank.
template <class Bank>
class Receiver {
 public:
  explicit Receiver(const ReceiverConfig& config)
      : config_(config),
        bank_(config.bank),
        interference_(impact::ComputeInterferenceTables(config.bank,
                                                        config.interference_test ? config.detection_multiple_q16 : 0)) {}

  const ReceiverConfig& config() const { return config_; }
  const Bank& bank() const { return bank_; }
  uint32_t overruns_total() const { return overruns_total_; }

  // Frames straight from a buffer (host replay); sink(const Measurement&).
  template <class Sink>
  void Process(const AdcFrame* frames, size_t n, Sink&& sink) {
    bank_.Process(frames, n, [&](const demod::WindowResult& r) { Emit(r, sink); });
  }

  // Frames that never arrived (overrun): windows stay aligned, flagged.
  template <class Sink>
  void Lose(uint64_t frames, uint32_t blocks, Sink&& sink) {
    overruns_total_ += blocks;
    bank_.Skip(frames, [&](const demod::WindowResult& r) { Emit(r, sink); });
  }

  // Everything the DMA ring holds now. Lost and corrupted blocks are counted
  // and their windows flagged. Returns the number of blocks processed.
  template <size_t kBlockFrames, size_t kBlocks, RingWriter kWriter, class Sink>
  uint32_t Drain(SampleRing<kBlockFrames, kBlocks, kWriter>& ring, Sink&& sink) {
    uint32_t processed = 0;
    BlockView block;
    while (ring.Claim(block)) {
      if (block.lost_before > 0) Lose(uint64_t{block.lost_before} * kBlockFrames, block.lost_before, sink);
      // The DMA may reach the block while it is processed: a window that
      // ends in a block found overwritten is flagged, and so is the next one
      // if the overwrite is seen only when the block is finished.
      bank_.Process(block.frames, block.count, [&](const demod::WindowResult& r) {
        if (!ring.Intact(block)) corrupted_pending_ = true;
        Emit(r, sink);
      });
      if (!ring.Finish(block)) {
        ++overruns_total_;
        corrupted_pending_ = true;
      }
      ++processed;
    }
    return processed;
  }

 private:
  template <class Sink>
  void Emit(const demod::WindowResult& r, Sink& sink) {
    Measurement m = MakeMeasurement(r, config_, interference_, overruns_total_);
    if (corrupted_pending_) {
      for (size_t k = 0; k < m.num_emitters; ++k) m.emitter[k].flags |= kFlagOverrun;
      corrupted_pending_ = false;
    }
    sink(static_cast<const Measurement&>(m));
  }

  ReceiverConfig config_;
  Bank bank_;
  impact::InterferenceTables interference_;
  uint32_t overruns_total_ = 0;
  bool corrupted_pending_ = false;
};

}  // namespace vlp
