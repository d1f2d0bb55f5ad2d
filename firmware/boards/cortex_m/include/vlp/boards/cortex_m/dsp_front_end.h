// The banks' front end for Cortex-M4 (DSP extension; part of
// vlp/boards/cortex_m/kernel_set.h): the IQ bank's
// split of frames into channel rows and the window statistics in two
// hand-scheduled passes (dsp_front_end.cpp) instead of the portable
// copy plus a strided loop per channel (~15 instructions per
// channel-sample before):
//   split   per two frames: one LDM, per word a 16-bit-lane range check
//           (USUB16 twice, then SEL picks the lane counts plus one), four
//           PKHs and four STRs: 27 instructions, 3.4 per channel-sample;
//   moments per channel row: SMLALD x*x (sum of squares, 64-bit) and
//           SMLAD x*1 (sum, 32-bit: a 1024-sample row is below 2^26):
//           11 per 8 samples.
// The counts are integers, so they equal the portable kernel's (fw-qemu
// compares every frame with the host replay). Rows of any even stride (the
// IQ bank's chunk rows, the Goertzel bank's) take the assembly; odd strides
// and Accumulate (frames without rows) the portable kernel.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/front_end.h"
#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

extern "C" {
// Splits 2*pairs frames into rows channel0 + c * stride (channel0
// word-aligned, stride = rails[2] bytes, a multiple of 4); returns the
// channel-samples outside (rails[0], +rails[1]) in 16-bit lanes: rails[0] =
// (low + 1) in both halves, rails[1] = the span high - low - 1 in both halves.
uint32_t vlp_split_frame_pairs(const vlp::AdcFrame* frames, uint32_t pairs, int16_t* channel0,
                               const uint32_t rails[3]);
// stats->sum += sum x, stats->sum_sq += sum x^2 over 8*octets samples of a
// word-aligned row, octets >= 1.
void vlp_row_moments(const int16_t* row, uint32_t octets, vlp::demod::ChannelStats* stats);
// demod::TaperRows over 2*pairs samples of 4 word-aligned rows (channel0,
// stride_bytes a multiple of 4): per sample pair and row one LDR, SMLABB and
// SMLATB (x w + 2^14, 32-bit), LSL, PKHTB (both >> 15 into one word), STR.
void vlp_taper_rows(int16_t* channel0, uint32_t stride_bytes, const int32_t* weights, uint32_t pairs);
}

namespace vlp::firmware {

struct DspFrontEnd {
  static uint32_t Accumulate(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                             demod::ChannelStats stats[kChannels]) {
    return demod::AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }

  static uint32_t SplitAndAccumulate(const AdcFrame* frames, size_t n, int16_t* channel0, size_t stride,
                                     int16_t clip_low, int16_t clip_high, demod::ChannelStats stats[kChannels]) {
    using demod::PortableFrontEnd;
    if (stride % 2 != 0)
      return PortableFrontEnd::SplitAndAccumulate(frames, n, channel0, stride, clip_low, clip_high, stats);
    uint32_t clipped = 0;
    if ((reinterpret_cast<uintptr_t>(channel0) & 3u) != 0 && n > 0) {
      clipped += PortableFrontEnd::SplitAndAccumulate(frames, 1, channel0, stride, clip_low, clip_high, stats);
      ++frames;
      ++channel0;
      --n;
    }
    const uint32_t pairs = static_cast<uint32_t>(n / 2);
    if (pairs > 0) {
      const uint32_t rails[3] = {Both(static_cast<uint32_t>(clip_low + 1)),
                                 Both(static_cast<uint32_t>(clip_high - clip_low - 1)),
                                 static_cast<uint32_t>(stride * sizeof(int16_t))};
      clipped += vlp_split_frame_pairs(frames, pairs, channel0, rails);
      const uint32_t samples = 2 * pairs, octets = samples / 8;
      for (size_t c = 0; c < kChannels; ++c) {
        const int16_t* row = channel0 + c * stride;
        if (octets > 0) vlp_row_moments(row, octets, &stats[c]);
        for (uint32_t t = 8 * octets; t < samples; ++t) {
          stats[c].sum += row[t];
          stats[c].sum_sq += static_cast<uint64_t>(int32_t{row[t]} * row[t]);
        }
      }
    }
    if ((n & 1u) != 0) {
      clipped += PortableFrontEnd::SplitAndAccumulate(frames + n - 1, 1, channel0 + n - 1, stride, clip_low,
                                                          clip_high, stats);
    }
    return clipped;
  }

  static void TaperRows(int16_t* channel0, size_t stride, const int32_t* weights, size_t n) {
    if (stride % 2 != 0) return demod::TaperRows(channel0, stride, weights, n);
    if ((reinterpret_cast<uintptr_t>(channel0) & 3u) != 0 && n > 0) {  // an odd start: one sample first
      demod::TaperRows(channel0, stride, weights, 1);
      ++channel0;
      ++weights;
      --n;
    }
    const uint32_t pairs = static_cast<uint32_t>(n / 2);
    if (pairs > 0) vlp_taper_rows(channel0, static_cast<uint32_t>(stride * sizeof(int16_t)), weights, pairs);
    if ((n & 1u) != 0) demod::TaperRows(channel0 + n - 1, stride, weights + n - 1, 1);
  }

 private:
  static uint32_t Both(uint32_t v) { return (v & 0xFFFFu) * 0x00010001u; }
};

}  // namespace vlp::firmware
