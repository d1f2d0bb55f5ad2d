// FDMA IQ demodulator bank, integrate-and-dump: K emitters x 4 channels.
//
// Per emitter the complex sum Z = sum_t x[t] e^{-j w t} over each window of N
// samples is accumulated chunk by chunk. Chunks are kChunkFrames samples from
// the window start (the last one shorter); within a chunk x is mixed with a reference table
// that starts at phase 0: Zc = sum x[t0+u] e^{-j w u}. The chunk's result is
// then rotated by the exact NCO phase of its first sample, e^{-j w t0}, and
// added: so the per-sample work is two 16x16 MACs per channel and emitter,
// and the phase stays exact (32-bit accumulator) across any window length.
//
// Formats (docs/fixed-point.md):
//   samples  int16;  reference tables Q15 (peak 32767);  chunk sums int64
//   (< 2^38);  rotation phasors Q30;  window sums int64, |I|,|Q| <= 2^15 *
//   32767 * 2^20 < 2^50 for N <= 2^20 — 13 bits of headroom.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/amplitude.h"
#include "vlp/demod/bank_config.h"
#include "vlp/demod/channel_stats.h"
#include "vlp/demod/mix_kernel.h"
#include "vlp/demod/window_clock.h"
#include "vlp/demod/window_result.h"
#include "vlp/demod/window_taper.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

template <class MixKernel>
class BasicIqDemodulatorBank {
 public:
  static constexpr uint32_t kChunkFrames = 256;
  static constexpr uint32_t kReferenceScale = 32767;  // Q15 peak of the tables

  BasicIqDemodulatorBank() = default;
  // config must pass Validate(); it is copied.
  explicit BasicIqDemodulatorBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    config_ = config;
    clock_ = WindowClock(config.window_samples);
    taper_ = WindowTaper(config.window_samples, config.taper_permille);
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      nco::Nco nco(config_.emitter[k].frequency_word);
      for (uint32_t u = 0; u < kChunkFrames; ++u) {
        const nco::CosSin cs = nco.Next();
        ref_cos_[k][u] = nco::RoundQ30ToQ15(cs.cos);
        ref_sin_[k][u] = nco::RoundQ30ToQ15(cs.sin);
      }
    }
    ClearWindow();
  }

  const BankConfig& config() const { return config_; }
  const WindowClock& clock() const { return clock_; }

  // Consumes n frames; calls sink(const WindowResult&) at each window end.
  // Chunks are aligned to the window start, never to the caller's blocks,
  // so any split of the stream into blocks gives the same bits.
  template <class Sink>
  void Process(const AdcFrame* frames, size_t n, Sink&& sink) {
    while (n > 0) {
      const uint32_t position = clock_.position();
      const uint32_t len = static_cast<uint32_t>(
          Min3(n < clock_.remaining() ? n : clock_.remaining(), kChunkFrames - chunk_position_,
               taper_.next_boundary(position) - position));
      MixIntoChunk(frames, len, position);
      clipped_ += AccumulateChannelStats(frames, len, config_.clip_low, config_.clip_high, stats_);
      clock_.Advance(len, true);
      frames += len;
      n -= len;
      if (chunk_position_ == kChunkFrames || clock_.window_complete()) CloseChunk();
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

  // n frames were lost (overrun): time moves on, their windows are short.
  template <class Sink>
  void Skip(uint64_t n, Sink&& sink) {
    if (chunk_position_ > 0) CloseChunk();
    while (n > 0) {
      const uint32_t len = static_cast<uint32_t>(n < clock_.remaining() ? n : clock_.remaining());
      clock_.Advance(len, false);
      n -= len;
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

 private:
  static constexpr size_t Min3(size_t a, size_t b, size_t c) {
    const size_t m = a < b ? a : b;
    return m < c ? m : c;
  }

  // Mixes len samples (all tapered or none, from window position
  // `position`) into the open chunk's partial sums, with the reference
  // tables from the chunk's current position.
  void MixIntoChunk(const AdcFrame* frames, uint32_t len, uint32_t position) {
    if (chunk_position_ == 0) chunk_start_ = static_cast<uint32_t>(clock_.now());
    if (taper_.tapered(position)) {
      for (uint32_t u = 0; u < len; ++u) {
        const int32_t w = taper_.WeightQ15(position + u);
        weight_sum_q15_ += static_cast<uint32_t>(w);
        for (size_t c = 0; c < kChannels; ++c)
          samples_[c][u] = static_cast<int16_t>((frames[u].ch[c] * w + (1 << 14)) >> 15);
      }
    } else {
      weight_sum_q15_ += uint64_t{len} * WindowTaper::kUnitWeightQ15;
      for (uint32_t u = 0; u < len; ++u) {
        for (size_t c = 0; c < kChannels; ++c) samples_[c][u] = frames[u].ch[c];
      }
    }
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      for (size_t c = 0; c < kChannels; ++c) {
        const DotPair d = MixKernel::Mix(samples_[c], ref_cos_[k] + chunk_position_,
                                         ref_sin_[k] + chunk_position_, len);
        partial_[k][c].with_cos += d.with_cos;
        partial_[k][c].with_sin += d.with_sin;
      }
    }
    chunk_position_ += len;
  }

  // Rotates the chunk's sums by the NCO phase of its first sample and adds
  // them to the window: Z += (C - jS) e^{-j w t0}.
  void CloseChunk() {
    // w * t0 mod 2^32: only t0's low 32 bits matter, exactly.
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      const nco::CosSin rot = nco::CosSinQ30(config_.emitter[k].frequency_word * chunk_start_);
      for (size_t c = 0; c < kChannels; ++c) {
        const DotPair d = partial_[k][c];
        // (C - jS) (cos - j sin) = (C cos - S sin) - j (S cos + C sin)
        ChannelIq& z = acc_[k][c];
        z.i += fixed::MulQ30Round(d.with_cos, rot.cos) - fixed::MulQ30Round(d.with_sin, rot.sin);
        z.q -= fixed::MulQ30Round(d.with_sin, rot.cos) + fixed::MulQ30Round(d.with_cos, rot.sin);
        partial_[k][c] = DotPair{};
      }
    }
    chunk_position_ = 0;
  }

  template <class Sink>
  void EmitWindow(Sink& sink) {
    WindowResult r;
    r.window_samples = clock_.window_samples();
    r.first_sample = clock_.window_start();
    r.window_index = static_cast<uint32_t>(r.first_sample / r.window_samples);
    r.missing_samples = clock_.missing();
    r.clipped_samples = clipped_;
    r.reference_scale = kReferenceScale;
    r.weight_sum_q15 = weight_sum_q15_;
    r.num_emitters = config_.num_emitters;
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      r.emitter[k].id = config_.emitter[k].id;
      for (size_t c = 0; c < kChannels; ++c) {
        r.emitter[k].channel[c] = acc_[k][c];
        r.emitter[k].amplitude_q8[c] = AmplitudeQ8(acc_[k][c], r.weight_sum_q15, kReferenceScale);
      }
    }
    for (size_t c = 0; c < kChannels; ++c) r.stats[c] = stats_[c];
    sink(static_cast<const WindowResult&>(r));
    clock_.StartNextWindow();
    ClearWindow();
  }

  void ClearWindow() {
    for (auto& e : partial_)
      for (auto& d : e) d = DotPair{};
    chunk_position_ = 0;
    for (auto& e : acc_)
      for (auto& z : e) z = ChannelIq{};
    for (auto& s : stats_) s = ChannelStats{};
    clipped_ = 0;
    weight_sum_q15_ = 0;
  }

  BankConfig config_{};
  WindowClock clock_{};
  WindowTaper taper_{};
  uint64_t weight_sum_q15_ = 0;
  int16_t ref_cos_[kMaxEmitters][kChunkFrames] = {};
  int16_t ref_sin_[kMaxEmitters][kChunkFrames] = {};
  int16_t samples_[kChannels][kChunkFrames] = {};
  DotPair partial_[kMaxEmitters][kChannels] = {};  // open chunk
  uint32_t chunk_position_ = 0;                     // samples in the open chunk
  uint32_t chunk_start_ = 0;                        // its first sample (low 32 bits)
  ChannelIq acc_[kMaxEmitters][kChannels] = {};
  ChannelStats stats_[kChannels] = {};
  uint32_t clipped_ = 0;
};

// The bank with the portable kernel: what the host replay runs unless it
// picks an optimised kernel (same bits, by test).
using IqDemodulatorBank = BasicIqDemodulatorBank<PortableMixKernel>;

}  // namespace vlp::demod
