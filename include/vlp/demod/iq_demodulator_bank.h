// FDMA IQ demodulator bank, integrate-and-dump: K emitters x 4 channels.
//
// Per emitter the complex sum Z = sum_t w_t x[t] e^{-j w t} over each window
// of N samples (w_t the optional taper) is accumulated chunk by chunk
// (chunked_window_bank.h). Within a chunk x is mixed with a reference table
// that starts at phase 0: Zc = sum x[t0+u] e^{-j w u}. The chunk's result is
// then rotated by the exact NCO phase of its first sample, e^{-j w t0}, and
// added: the per-sample work is two 16x16 MACs per channel and emitter, and
// the phase stays exact (32-bit accumulator) across any window length.
//
// Formats (docs/fixed-point.md):
//   samples  int16 (tapered ones rounded from x * w_Q15);  reference tables
//   Q15 (peak 32767);  chunk sums int64 (< 2^40);  rotation phasors Q30;
//   window sums int64, |I|,|Q| <= 2^15 * 32767 * 2^20 < 2^50 for N <= 2^20.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/front_end.h"
#include "vlp/demod/kernel_policies.h"
#include "vlp/demod/chunked_window_bank.h"
#include "vlp/demod/mix_kernel.h"
#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// 1024-sample chunks: the rotation at each chunk's end (16 64x32-bit
// products per emitter) is then a small share of an MCU's time, and the
// tables stay at 4 KiB per emitter.
inline constexpr uint32_t kIqChunkFrames = 1024;

template <class MixKernel, class FrontEnd = PortableFrontEnd>
class BasicIqDemodulatorBank
    : public ChunkedWindowBank<BasicIqDemodulatorBank<MixKernel, FrontEnd>, kIqChunkFrames, FrontEnd> {
  using Base = ChunkedWindowBank<BasicIqDemodulatorBank<MixKernel, FrontEnd>, kIqChunkFrames, FrontEnd>;
  friend Base;
  static_assert(CheckMixKernel<MixKernel, kIqChunkFrames>(), "the IQ bank's mix kernel (kernel_policies.h)");

 public:
  using Base::kChunkFrames;
  static constexpr uint32_t kReferenceScale = 32767;  // Q15 peak of the tables
  using Reference = typename MixKernel::template Reference<kChunkFrames>;

  BasicIqDemodulatorBank() = default;
  // config must pass Validate(); it is copied.
  explicit BasicIqDemodulatorBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    Base::ConfigureWindows(config);
    num_emitters_ = config.num_emitters;
    for (size_t k = 0; k < num_emitters_; ++k) {
      word_[k] = config.emitter[k].frequency_word;
      nco::Nco nco(word_[k]);
      for (uint32_t u = 0; u < kChunkFrames; ++u) {
        const nco::CosSin cs = nco.Next();
        ref_[k].Set(u, nco::RoundQ30ToQ15(cs.cos), nco::RoundQ30ToQ15(cs.sin));
      }
    }
    for (auto& e : partial_)
      for (auto& d : e) d = DotPair{};
  }

  uint32_t reference_scale() const { return kReferenceScale; }

 private:
  // Splits len frames into the channel buffers at the chunk position (the
  // tables' position too, so that a kernel sees both with one alignment),
  // tapered where the window says, and mixes them into the open chunk's
  // partial sums. The statistics take the raw frames.
  uint32_t MixSegment(const AdcFrame* frames, uint32_t len, const int32_t* weights,
                      uint32_t chunk_position) {
    const uint32_t clipped = Base::SplitAndAccumulateStats(frames, len, &samples_[0][chunk_position], kChunkFrames);
    if (weights != nullptr) FrontEnd::TaperRows(&samples_[0][chunk_position], kChunkFrames, weights, len);
    for (size_t c = 0; c < kChannels; ++c) {
      MixKernel::MixEmitters(&samples_[c][chunk_position], ref_, num_emitters_, chunk_position, len,
                             &partial_[0][c], kChannels);
    }
    return clipped;
  }

  // Z += (C - jS) e^{-j w t0}, t0 the chunk's first sample; w t0 mod 2^32
  // needs only t0's low 32 bits, exactly.
  void CloseChunk(uint32_t chunk_start, uint32_t /*chunk_length*/) {
    auto& sums = Base::window_sums();
    for (size_t k = 0; k < num_emitters_; ++k) {
      const nco::CosSin rot = nco::CosSinQ30(word_[k] * chunk_start);
      for (size_t c = 0; c < kChannels; ++c) {
        const DotPair d = partial_[k][c];
        // (C - jS) (cos - j sin) = (C cos - S sin) - j (S cos + C sin)
        sums[k][c].i += fixed::MulQ30Round(d.with_cos, rot.cos) - fixed::MulQ30Round(d.with_sin, rot.sin);
        sums[k][c].q -= fixed::MulQ30Round(d.with_sin, rot.cos) + fixed::MulQ30Round(d.with_cos, rot.sin);
        partial_[k][c] = DotPair{};
      }
    }
  }

  size_t num_emitters_ = 0;
  uint32_t word_[kMaxEmitters] = {};
  Reference ref_[kMaxEmitters] = {};
  alignas(4) int16_t samples_[kChannels][kChunkFrames] = {};  // the open chunk, channel-major
  DotPair partial_[kMaxEmitters][kChannels] = {};  // the open chunk
};

// The bank with the portable kernel: what the firmware runs, and the host
// replay unless it picks an optimised kernel (same bits, by test).
using IqDemodulatorBank = BasicIqDemodulatorBank<PortableMixKernel>;

}  // namespace vlp::demod
