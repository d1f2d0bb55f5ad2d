// What the IQ and Goertzel banks share: windows aligned to absolute time,
// chunks aligned to the window start (so any split of the stream into
// blocks gives the same bits; a chunk also closes at N/2), the taper,
// per-channel statistics (raw and taper-weighted), the first half's sums,
// clip counting, overrun skips, and the WindowResult handed to the sink.
//
// A bank derives from ChunkedWindowBank<Bank, kChunkFrames, FrontEnd>
// (CRTP; FrontEnd as PortableFrontEnd in front_end.h) and
// provides:
//   uint32_t MixSegment(const AdcFrame* frames, uint32_t len, const int32_t* weights,
//                       uint32_t chunk_position);
//       add len frames to the open chunk; weights[u] (Q15) when the segment is
//       tapered, nullptr when every weight is 1; add the raw frames to the
//       statistics (AccumulateStats, or SplitAndAccumulateStats where the
//       bank wants the channels apart) and return their clipped count;
//   void CloseChunk(uint32_t chunk_start, uint32_t chunk_length);
//       add the chunk's contribution to window_sums() and restart the chunk;
//   uint32_t reference_scale() const;   see WindowResult
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/amplitude.h"
#include "vlp/demod/bank_config.h"
#include "vlp/demod/front_end.h"
#include "vlp/demod/kernel_policies.h"
#include "vlp/demod/tone_sums.h"
#include "vlp/demod/window_clock.h"
#include "vlp/demod/window_result.h"
#include "vlp/demod/window_taper.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

template <class Bank, uint32_t kChunk, class FrontEnd>
class ChunkedWindowBank {
  static_assert(CheckFrontEnd<FrontEnd>(), "the bank's front end (kernel_policies.h)");

 public:
  static constexpr uint32_t kChunkFrames = kChunk;

  const BankConfig& config() const { return config_; }
  const WindowClock& clock() const { return clock_; }

  // Consumes n frames; calls sink(const WindowResult&) at each window end.
  template <class Sink>
  void Process(const AdcFrame* frames, size_t n, Sink&& sink) {
    while (n > 0) {
      // A segment stays inside one window, one chunk and one taper zone.
      const uint32_t position = clock_.position();
      uint32_t len = kChunk - chunk_position_;
      if (n < len) len = static_cast<uint32_t>(n);
      if (clock_.remaining() < len) len = clock_.remaining();
      if (taper_.next_boundary(position) - position < len) len = taper_.next_boundary(position) - position;
      if (position < half_ && half_ - position < len) len = half_ - position;
      if (chunk_position_ == 0) chunk_start_ = static_cast<uint32_t>(clock_.now());
      const int32_t* weights = nullptr;
      if (taper_.tapered(position)) {
        FillWeights(position, len);
        weights = weights_;
      } else {
        weight_sum_q15_ += uint64_t{len} * WindowTaper::kUnitWeightQ15;
        weight_sq_sum_q30_ += uint64_t{len} << 30;
      }
      clipped_ += bank().MixSegment(frames, len, weights, chunk_position_);
      if (weights != nullptr) AccumulateTaperedMoments(frames, len);
      chunk_position_ += len;
      clock_.Advance(len, true);
      SnapshotAtHalf();
      frames += len;
      n -= len;
      if (chunk_position_ == kChunk || clock_.window_complete()) CloseOpenChunk();
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

  // n frames were lost (overrun): time moves on, their windows are short.
  template <class Sink>
  void Skip(uint64_t n, Sink&& sink) {
    CloseOpenChunk();
    while (n > 0) {
      uint32_t len = static_cast<uint32_t>(n < clock_.remaining() ? n : clock_.remaining());
      const uint32_t position = clock_.position();
      if (position < half_ && half_ - position < len) len = half_ - position;
      clock_.Advance(len, false);
      SnapshotAtHalf();
      n -= len;
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

 protected:
  void ConfigureWindows(const BankConfig& config) {
    config_ = config;
    clock_ = WindowClock(config.window_samples);
    taper_ = WindowTaper(config.window_samples, config.taper_permille);
    half_ = config.window_samples / 2;
    for (size_t k = 0; k < config.num_emitters && k < kMaxEmitters; ++k)
      tone_sums_[k] = ComputeTaperedToneSums(taper_, config.emitter[k].frequency_word, config.window_samples);
    const uint32_t t = taper_.taper_samples();
    taper_table_length_ = t <= kTaperTableMax ? t : 0;
    for (uint32_t p = 0; p < taper_table_length_; ++p)
      taper_table_[p] = static_cast<int16_t>(taper_.WeightQ15(p));
    ClearWindow();
  }

  // The raw frames' statistics; returns their clipped channel-samples.
  uint32_t AccumulateStats(const AdcFrame* frames, uint32_t len) {
    return FrontEnd::Accumulate(frames, len, config_.clip_low, config_.clip_high, stats_);
  }
  // The same, and channel c of frame t to channel0[c * stride + t].
  uint32_t SplitAndAccumulateStats(const AdcFrame* frames, uint32_t len, int16_t* channel0, size_t stride) {
    return FrontEnd::SplitAndAccumulate(frames, len, channel0, stride, config_.clip_low, config_.clip_high,
                                           stats_);
  }

  // The window's complex sums Z, per emitter and channel.
  ChannelIq (&window_sums())[kMaxEmitters][kChannels] { return sums_; }

 private:
  Bank& bank() { return static_cast<Bank&>(*this); }

  // weights_[u] = the taper's weight at position + u (a tapered segment:
  // one zone). From the table of the rising zone where it fits (the falling
  // zone is its mirror), else computed: the same numbers either way.
  void FillWeights(uint32_t position, uint32_t len) {
    const uint32_t t = taper_.taper_samples();
    uint64_t sum = 0;
    uint64_t sum_sq = 0;
    if (taper_table_length_ == t && t > 0) {
      if (position < t) {
        for (uint32_t u = 0; u < len; ++u) weights_[u] = taper_table_[position + u];
      } else {
        const uint32_t mirror = clock_.window_samples() - 1 - position;
        for (uint32_t u = 0; u < len; ++u) weights_[u] = taper_table_[mirror - u];
      }
    } else {
      for (uint32_t u = 0; u < len; ++u) weights_[u] = taper_.WeightQ15(position + u);
    }
    for (uint32_t u = 0; u < len; ++u) {
      const uint32_t w = static_cast<uint32_t>(weights_[u]);
      sum += w;
      sum_sq += uint64_t{w} * w;
    }
    weight_sum_q15_ += sum;
    weight_sq_sum_q30_ += sum_sq;
  }

  // The taper's share of the weighted moments: samples in the open segment's
  // zone (weights_) add (w - 1) x (Q15, exact: |.| <= 2^30 per sample) and
  // (w - 1) x^2, the latter summed in Q15 per chunk (<= 1024 * 2^45) and
  // rounded to LSB^2 when the chunk closes (chunks are aligned to the window:
  // the same bits for any split of the stream). 32 x 32 -> 64-bit products
  // only (one SMLAL / UMLAL each on the M4).
  void AccumulateTaperedMoments(const AdcFrame* frames, uint32_t len) {
    // A channel at a time: its two 64-bit sums stay in registers (all
    // eight would not fit the M4's).
    for (size_t c = 0; c < kChannels; ++c) {
      int64_t sum = 0;
      uint64_t sq = 0;
      for (uint32_t u = 0; u < len; ++u) {
        const int32_t dw = weights_[u] - WindowTaper::kUnitWeightQ15;  // [-2^15, 0]
        const int32_t x = frames[u].ch[c];
        sum += int64_t{dw} * x;
        sq += uint64_t{static_cast<uint32_t>(-dw)} * static_cast<uint32_t>(x * x);
      }
      taper_sum_q15_[c] += sum;
      chunk_taper_sq_q15_[c] += sq;
    }
  }

  // The first half's weighted sums and complex sums (the noise estimate's
  // detrend, the interference test): segments end at N/2, and the chunk
  // closes there, so the sums then hold exactly the first half.
  void SnapshotAtHalf() {
    if (clock_.position() != half_) return;
    CloseOpenChunk();
    for (size_t k = 0; k < config_.num_emitters; ++k)
      for (size_t c = 0; c < kChannels; ++c) first_half_iq_[k][c] = sums_[k][c];
    for (size_t c = 0; c < kChannels; ++c)
      first_half_sum_q15_[c] = stats_[c].sum * WindowTaper::kUnitWeightQ15 + taper_sum_q15_[c];
    first_half_weight_q15_ = weight_sum_q15_;
  }

  void CloseOpenChunk() {
    for (size_t c = 0; c < kChannels; ++c) {
      taper_sum_sq_[c] -= static_cast<int64_t>((chunk_taper_sq_q15_[c] + (uint64_t{1} << 14)) >> 15);
      chunk_taper_sq_q15_[c] = 0;
    }
    if (chunk_position_ == 0) return;
    bank().CloseChunk(chunk_start_, chunk_position_);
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
    r.reference_scale = bank().reference_scale();
    r.weight_sum_q15 = weight_sum_q15_;
    r.weight_sq_sum_q30 = weight_sq_sum_q30_;
    r.num_emitters = config_.num_emitters;
    for (size_t c = 0; c < kChannels; ++c) {
      r.weighted[c].sum_q15 = stats_[c].sum * WindowTaper::kUnitWeightQ15 + taper_sum_q15_[c];
      r.weighted[c].sum_sq = static_cast<int64_t>(stats_[c].sum_sq) + taper_sum_sq_[c];
      r.first_half_sum_q15[c] = first_half_sum_q15_[c];
    }
    r.first_half_weight_q15 = first_half_weight_q15_;
    const double amplitude_factor = AmplitudeQ8Factor(r.weight_sum_q15, r.reference_scale);
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      r.emitter[k].id = config_.emitter[k].id;
      r.emitter[k].frequency_word = config_.emitter[k].frequency_word;
      r.emitter[k].tone_sums = tone_sums_[k];
      for (size_t c = 0; c < kChannels; ++c) {
        r.emitter[k].channel[c] = sums_[k][c];
        r.emitter[k].first_half[c] = first_half_iq_[k][c];
        r.emitter[k].amplitude_q8[c] = AmplitudeQ8(sums_[k][c], amplitude_factor);
      }
    }
    for (size_t c = 0; c < kChannels; ++c) r.stats[c] = stats_[c];
    sink(static_cast<const WindowResult&>(r));
    clock_.StartNextWindow();
    ClearWindow();
  }

  void ClearWindow() {
    for (auto& e : sums_)
      for (auto& z : e) z = ChannelIq{};
    for (auto& e : first_half_iq_)
      for (auto& z : e) z = ChannelIq{};
    for (auto& s : stats_) s = ChannelStats{};
    for (size_t c = 0; c < kChannels; ++c) {
      taper_sum_q15_[c] = 0;
      taper_sum_sq_[c] = 0;
      chunk_taper_sq_q15_[c] = 0;
      first_half_sum_q15_[c] = 0;
    }
    first_half_weight_q15_ = 0;
    clipped_ = 0;
    weight_sum_q15_ = 0;
    weight_sq_sum_q30_ = 0;
    chunk_position_ = 0;
  }

  BankConfig config_{};
  WindowClock clock_{};
  WindowTaper taper_{};
  ChannelIq sums_[kMaxEmitters][kChannels] = {};
  ChannelIq first_half_iq_[kMaxEmitters][kChannels] = {};
  ChannelStats stats_[kChannels] = {};
  int64_t taper_sum_q15_[kChannels] = {};       // sum (w - 1) x over the tapers, Q15
  int64_t taper_sum_sq_[kChannels] = {};        // sum over chunks of round(sum (w - 1) x^2), LSB^2
  uint64_t chunk_taper_sq_q15_[kChannels] = {}; // sum (1 - w) x^2 in the open chunk, Q15
  int64_t first_half_sum_q15_[kChannels] = {};  // sum w x over the first half, Q15
  uint64_t first_half_weight_q15_ = 0;
  uint32_t half_ = 0;                           // N / 2
  TaperedToneSums tone_sums_[kMaxEmitters] = {};
  // The rising taper's weights, for tapers up to kTaperTableMax samples (10 %
  // of windows up to 40 960 samples); longer ones are computed per sample.
  static constexpr uint32_t kTaperTableMax = 2048;
  int16_t taper_table_[kTaperTableMax] = {};
  uint32_t taper_table_length_ = 0;
  int32_t weights_[kChunk] = {};
  uint64_t weight_sum_q15_ = 0;
  uint64_t weight_sq_sum_q30_ = 0;  // <= 2^20 * 2^30
  uint32_t clipped_ = 0;
  uint32_t chunk_position_ = 0;  // samples in the open chunk
  uint32_t chunk_start_ = 0;     // its first sample (low 32 bits of the index)
};

}  // namespace vlp::demod
