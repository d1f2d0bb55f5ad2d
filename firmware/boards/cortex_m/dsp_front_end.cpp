// The two passes of DspFrontEnd (dsp_front_end.h): rows 0/1
// from r2, rows 2/3 from r3 = r2 + 2 strides.
#include "vlp/boards/cortex_m/dsp_front_end.h"

#include <stddef.h>

// The layouts the assembly reads at fixed offsets: a change on the C++ side
// must fail to build.
namespace vlp::firmware {
static_assert(sizeof(AdcFrame) == 8 && offsetof(AdcFrame, ch) == 0 && kChannels == 4,
              "ldm of two frames = 4 words, 4 rows");
static_assert(sizeof(demod::ChannelStats) == 16 && offsetof(demod::ChannelStats, sum) == 0 &&
                  offsetof(demod::ChannelStats, sum_sq) == 8,
              "vlp_row_moments: {int64 sum at #0, uint64 sum_sq at #8}");
}  // namespace vlp::firmware

asm(R"(
  .syntax unified
  .thumb

@ uint32_t vlp_split_frame_pairs(frames r0, pairs r1, channel0 r2, rails r3)
@ r4-r7 two frames, r8 scratch, r9 counts + 1, r10 low + 1, r11 span,
@ r12 the row stride in bytes (rows 1/3 by register offset), lr counts
@ (16-bit lanes, < 2^13 for 1024 frames).
  .section .text.vlp_split_frame_pairs,"ax",%progbits
  .global vlp_split_frame_pairs
  .type vlp_split_frame_pairs, %function
  .thumb_func
vlp_split_frame_pairs:
  push {r4-r11, lr}
  ldrd r10, r11, [r3]
  ldr r12, [r3, #8]
  movs lr, #0
  add.w r3, r2, r12, lsl #1
1:
  ldm r0!, {r4, r5, r6, r7}
  .irp w, r4, r5, r6, r7
  add r9, lr, #0x00010001
  usub16 r8, \w, r10
  usub16 r8, r8, r11
  sel lr, r9, lr
  .endr
  pkhbt r8, r4, r6, lsl #16
  pkhtb r6, r6, r4, asr #16
  pkhbt r4, r5, r7, lsl #16
  pkhtb r7, r7, r5, asr #16
  str r6, [r2, r12]
  str r8, [r2], #4
  str r7, [r3, r12]
  str r4, [r3], #4
  subs r1, r1, #1
  bne 1b
  uxth r0, lr
  add.w r0, r0, lr, lsr #16
  pop {r4-r11, pc}
  .size vlp_split_frame_pairs, .-vlp_split_frame_pairs

@ void vlp_taper_rows(channel0 r0, stride_bytes r1, weights r2, pairs r3)
@ rows r0, r4, r5, r6; r7/r8 the pair's weights (Q15 <= 32767, so their
@ bottom halves), r12 = 2^14; per row: r9 = x1:x0, r10 = x0 w0 + 2^14,
@ r11 = x1 w1 + 2^14, then [x1 w1 >> 15 : x0 w0 >> 15] back.
  .section .text.vlp_taper_rows,"ax",%progbits
  .global vlp_taper_rows
  .type vlp_taper_rows, %function
  .thumb_func
vlp_taper_rows:
  push {r4-r11, lr}
  add.w r4, r0, r1
  add.w r5, r4, r1
  add.w r6, r5, r1
  mov.w r12, #0x4000
1:
  ldrd r7, r8, [r2], #8
  .irp row, r0, r4, r5, r6
  ldr r9, [\row]
  smlabb r10, r9, r7, r12
  smlatb r11, r9, r8, r12
  lsl.w r11, r11, #1
  pkhtb r9, r11, r10, asr #15
  str r9, [\row], #4
  .endr
  subs r3, r3, #1
  bne 1b
  pop {r4-r11, pc}
  .size vlp_taper_rows, .-vlp_taper_rows

@ void vlp_row_moments(row r0, octets r1, stats r2 {int64 sum; uint64 sum_sq})
  .section .text.vlp_row_moments,"ax",%progbits
  .global vlp_row_moments
  .type vlp_row_moments, %function
  .thumb_func
vlp_row_moments:
  push {r4-r10, lr}
  movs r8, #0
  movs r9, #0
  movs r10, #0
  mov.w lr, #0x00010001
1:
  ldm r0!, {r4, r5, r6, r7}
  smlald r8, r9, r4, r4
  smlald r8, r9, r5, r5
  smlald r8, r9, r6, r6
  smlald r8, r9, r7, r7
  smlad r10, r4, lr, r10
  smlad r10, r5, lr, r10
  smlad r10, r6, lr, r10
  smlad r10, r7, lr, r10
  subs r1, r1, #1
  bne 1b
  ldrd r4, r5, [r2]
  adds r4, r4, r10
  adc.w r5, r5, r10, asr #31
  strd r4, r5, [r2]
  ldrd r4, r5, [r2, #8]
  adds r4, r4, r8
  adcs r5, r5, r9
  strd r4, r5, [r2, #8]
  pop {r4-r10, pc}
  .size vlp_row_moments, .-vlp_row_moments
)");
