// The resonator steps of SmmlarResonateRotateKernel (smmlar_resonate_rotate_kernel.h):
// vlp_resonate_lanes{1,2,3} (int32 frames) and vlp_resonate_rows{1,2,3}_
// shift{5,9} (int16 rows), one function per group size, each a chunk's
// 96 steps unrolled with the lanes' states, coefficients and the shared
// input in registers (3 lanes: 3 x 4 + x + pointer = r0-r12, lr); the
// four-lane n = 2 variants; and vlp_add_runs, the per-run rotation.
//
// Step t (even): B = x - B; B += n * A (MLA); B += (f * A + 2^31) >> 32 (SMMLAR)
// for each lane, where A = s[t-1], B = s[t-2] become B = s[t], A = s[t-1];
// odd steps swap the roles. All in 32-bit arithmetic mod 2^32: the
// portable kernel's ResonatorStep (vlp/demod/resonate_rotate_kernel.h).
//
// A group of len < 96 samples enters the unrolled code at step j = 96 - len
// (every step is 4 + 12 n bytes of 32-bit instructions): the input pointer
// moves back by j frames, and for odd j the states start in swapped roles,
// so the last step (odd) always leaves s[len-1] in A and s[len-2] in B.
#include "vlp/boards/cortex_m/smmlar_resonate_rotate_kernel.h"

#include <stddef.h>

// The assembly below reads these layouts at fixed offsets and unrolls a run:
// a change on the C++ side must fail to build, not compute wrong sums.
//
// The unrolled run length reaches the assembly as the symbol vlp_max_run
// (.rept vlp_max_run / 2, rsb #vlp_max_run), from VLP_MAX_RUN, which must be
// the bank's longest run: the assembly holds no run length of its own.
#define VLP_MAX_RUN 96
#define VLP_STRINGIFY(x) #x
#define VLP_TO_STRING(x) VLP_STRINGIFY(x)
namespace vlp::firmware {
static_assert(VLP_MAX_RUN == demod::kGoertzelChunkFrames && VLP_MAX_RUN == SmmlarResonateRotateKernel::kMaxRun,
              "vlp_max_run (the unrolled steps) is the bank's longest run");
static_assert(VLP_MAX_RUN % 2 == 0 && VLP_MAX_RUN <= 255, "steps unrolled in pairs; rsb's 8-bit immediate");
static_assert(sizeof(ResonatorGroupArgs) == 20 && sizeof(ResonatorRowGroupArgs) == 20 && sizeof(RunRotationArgs) == 32,
              "the argument blocks: 5 and 8 words");
static_assert(sizeof(int32_t[kChannels]) == 16 && sizeof(nco::kSineTable.value[0]) == 4,
              "int32 frames 16 bytes apart (ldr [r0, #16 t]); int32 sine table entries");
static_assert(kChannels == 4, "x frames 16 bytes apart, coefficient pairs 32 bytes and states 16 bytes per lane");
static_assert(offsetof(ResonatorGroupArgs, x) == 0 && offsetof(ResonatorGroupArgs, len) == 4 &&
                  offsetof(ResonatorGroupArgs, coefficient) == 8 && offsetof(ResonatorGroupArgs, s1) == 12 &&
                  offsetof(ResonatorGroupArgs, s2) == 16,
              "vlp_resonate_*: ldr [r0, #4/#8], ldrd [r0, #12]");
static_assert(offsetof(ResonatorRowGroupArgs, x) == 0 && offsetof(ResonatorRowGroupArgs, len) == 4 &&
                  offsetof(ResonatorRowGroupArgs, coefficient) == 8 && offsetof(ResonatorRowGroupArgs, s1) == 12 &&
                  offsetof(ResonatorRowGroupArgs, s2) == 16,
              "vlp_resonate_rows*: the same offsets");
static_assert(offsetof(RunRotationArgs, last) == 0 && offsetof(RunRotationArgs, word) == 4 &&
                  offsetof(RunRotationArgs, step) == 8 && offsetof(RunRotationArgs, s1) == 12 &&
                  offsetof(RunRotationArgs, s2) == 16 && offsetof(RunRotationArgs, sums) == 20 &&
                  offsetof(RunRotationArgs, count) == 24 && offsetof(RunRotationArgs, sine_table) == 28,
              "vlp_add_runs: ldr [r0, #0..#28]");
static_assert(sizeof(nco::CosSin) == 8 && offsetof(nco::CosSin, sin) == 4, "vlp_add_runs: ldrd {cos, sin}, #8");
static_assert(sizeof(demod::ChannelIq) == 16 && offsetof(demod::ChannelIq, q) == 8,
              "vlp_add_runs: the sums' {int64 i, int64 q}");
static_assert(nco::kSineTableSize == 1024, "vlp_add_runs: 10-bit table index (ubfx #0, #10)");
}  // namespace vlp::firmware

asm(".equ vlp_max_run, " VLP_TO_STRING(VLP_MAX_RUN) "\n" R"(
  .syntax unified
  .thumb

@ One lane's step: \b = \x - \b + \k * \a + ((\f * \a + 2^31) >> 32)
.macro vlp_lane_step x, a, b, k, f
  sub.w \b, \x, \b
  mla \b, \k, \a, \b
  smmlar \b, \f, \a, \b
.endm

@ The same from an int16 sample: \b = (\x << \shift) - \b + ... (RSB with
@ the shifted operand in place of SUB: the same instruction count).
.macro vlp_lane_step_rows x, a, b, k, f, shift
  rsb.w \b, \b, \x, lsl #\shift
  mla \b, \k, \a, \b
  smmlar \b, \f, \a, \b
.endm

.macro vlp_lane x, a, b, k, f, shift
  .if \shift < 0
    vlp_lane_step \x, \a, \b, \k, \f
  .else
    vlp_lane_step_rows \x, \a, \b, \k, \f, \shift
  .endif
.endm

@ One sample for n lanes; parity 0: B (r3, r5, r7) from A (r2, r4, r6).
@ shift < 0: int32 frames 16 bytes apart; else an int16 row, x 2^shift.
.macro vlp_sample n, parity, shift
  .if \shift < 0
    ldr.w r12, [r0, #(16 * vlp_t)]
  .else
    ldrsh.w r12, [r0, #(2 * vlp_t)]
  .endif
  .if \parity == 0
    vlp_lane r12, r2, r3, r8, r9, \shift
    .if \n >= 2
      vlp_lane r12, r4, r5, r10, r11, \shift
    .endif
    .if \n >= 3
      vlp_lane r12, r6, r7, lr, r1, \shift
    .endif
  .else
    vlp_lane r12, r3, r2, r8, r9, \shift
    .if \n >= 2
      vlp_lane r12, r5, r4, r10, r11, \shift
    .endif
    .if \n >= 3
      vlp_lane r12, r7, r6, lr, r1, \shift
    .endif
  .endif
  .set vlp_t, vlp_t + 1
.endm

@ void name(const ResonatorGroupArgs* g r0): {x, len <= vlp_max_run, coefficient, s1, s2}
@ lanes i < n: x[16 t] bytes (int16 rows: x[2 t]), coefficient pair at 32 i,
@ states at 16 i.
.macro vlp_resonator_function name, n, shift=-1
  .section .text.\name,"ax",%progbits
  .global \name
  .type \name, %function
  .thumb_func
  .p2align 2
\name:
  push {r0, r4-r11, lr}
  ldr r12, [r0, #8]
  ldrd r8, r9, [r12]
  .if \n >= 2
    ldrd r10, r11, [r12, #32]
  .endif
  .if \n >= 3
    ldrd lr, r1, [r12, #64]
  .endif
  ldr r12, [r0, #4]
  rsb r12, r12, #vlp_max_run
  ldrd r2, r3, [r0, #12]
  tst r12, #1
  ittt ne
  movne r4, r2
  movne r2, r3
  movne r3, r4
  .if \n >= 2
    ldr r4, [r2, #16]
    ldr r5, [r3, #16]
  .endif
  .if \n >= 3
    ldr r6, [r2, #32]
    ldr r7, [r3, #32]
  .endif
  ldr r2, [r2]
  ldr r3, [r3]
  ldr r0, [r0]
  .if \shift < 0
    sub.w r0, r0, r12, lsl #4
  .else
    sub.w r0, r0, r12, lsl #1
  .endif
  .if \n == 3
    add.w r12, r12, r12, lsl #2
    lsl.w r12, r12, #3
  .elseif \n == 2
    rsb.w r12, r12, r12, lsl #3
    lsl.w r12, r12, #2
  .else
    lsl.w r12, r12, #4
  .endif
  add pc, r12
  nop
  .set vlp_t, 0
  .rept vlp_max_run / 2
    vlp_sample \n, 0, \shift
    vlp_sample \n, 1, \shift
  .endr
  ldr r12, [sp]
  ldrd r0, r1, [r12, #12]
  str r2, [r0]
  str r3, [r1]
  .if \n >= 2
    str r4, [r0, #16]
    str r5, [r1, #16]
  .endif
  .if \n >= 3
    str r6, [r0, #32]
    str r7, [r1, #32]
  .endif
  pop {r0, r4-r11, pc}
  .size \name, .-\name
.endm

@ Four lanes of integer part n = 2 (every emitter at 40-110 kHz of 1 MS/s)
@ from an int16 row (or int32 frames): n s1 is an ADD of the shifted operand, so the four
@ MLA coefficients' registers hold a fourth lane. Lanes (A, B, f): (r2, r3,
@ r8), (r4, r5, r9), (r6, r7, r10), (r11, lr, r1); every step 4 + 4 * 12
@ bytes (all 32-bit encodings).
.macro vlp_lane_step_rows_n2 x, a, b, f, shift
  .if \shift < 0
    sub.w \b, \x, \b
  .else
    rsb.w \b, \b, \x, lsl #\shift
  .endif
  add.w \b, \b, \a, lsl #1
  smmlar \b, \f, \a, \b
.endm

.macro vlp_sample4_n2 parity, shift
  .if \shift < 0
    ldr.w r12, [r0, #(16 * vlp_t)]
  .else
    ldrsh.w r12, [r0, #(2 * vlp_t)]
  .endif
  .if \parity == 0
    vlp_lane_step_rows_n2 r12, r2, r3, r8, \shift
    vlp_lane_step_rows_n2 r12, r4, r5, r9, \shift
    vlp_lane_step_rows_n2 r12, r6, r7, r10, \shift
    vlp_lane_step_rows_n2 r12, r11, lr, r1, \shift
  .else
    vlp_lane_step_rows_n2 r12, r3, r2, r8, \shift
    vlp_lane_step_rows_n2 r12, r5, r4, r9, \shift
    vlp_lane_step_rows_n2 r12, r7, r6, r10, \shift
    vlp_lane_step_rows_n2 r12, lr, r11, r1, \shift
  .endif
  .set vlp_t, vlp_t + 1
.endm

@ void name(const ResonatorRowGroupArgs* g r0), four lanes, n = 2 each
@ (shift < 0: ResonatorGroupArgs, int32 frames).
.macro vlp_resonator4_n2_function name, shift
  .section .text.\name,"ax",%progbits
  .global \name
  .type \name, %function
  .thumb_func
  .p2align 2
\name:
  push {r0, r4-r11, lr}
  ldr r12, [r0, #8]
  ldr r8, [r12, #4]
  ldr r9, [r12, #36]
  ldr r10, [r12, #68]
  ldr r1, [r12, #100]
  ldr lr, [r0, #4]
  rsb lr, lr, #vlp_max_run
  ldrd r2, r3, [r0, #12]
  tst lr, #1
  ittt ne
  movne r4, r2
  movne r2, r3
  movne r3, r4
  ldr r4, [r2, #16]
  ldr r5, [r3, #16]
  ldr r6, [r2, #32]
  ldr r7, [r3, #32]
  ldr r11, [r2, #48]
  ldr r0, [r0]
  .if \shift < 0
    sub.w r0, r0, lr, lsl #4
  .else
    sub.w r0, r0, lr, lsl #1
  .endif
  add.w r12, lr, lr, lsl #1
  rsb.w r12, r12, lr, lsl #4
  lsl.w r12, r12, #2
  ldr lr, [r3, #48]
  ldr r2, [r2]
  ldr r3, [r3]
  add pc, r12
  nop
  .set vlp_t, 0
  .rept vlp_max_run / 2
    vlp_sample4_n2 0, \shift
    vlp_sample4_n2 1, \shift
  .endr
  ldr r12, [sp]
  ldrd r0, r1, [r12, #12]
  str r2, [r0]
  str r3, [r1]
  str r4, [r0, #16]
  str r5, [r1, #16]
  str r6, [r0, #32]
  str r7, [r1, #32]
  str r11, [r0, #48]
  str lr, [r1, #48]
  pop {r0, r4-r11, pc}
  .size \name, .-\name
.endm

@ void vlp_add_runs(const RunRotationArgs* r0: {last, word, step, s1, s2,
@ sums, count, table}). Per emitter, the phasors: phase = word * last;
@ index = (phase + 2^21) >> 22, residual = phase - (index << 22); s0, c0
@ from the table; d = smmulr(8 residual, pi Q29); h = smmulr(d, d);
@ sin0 = s0 + smmulr(2d, c0) - smmulr(2h, s0), cos0 = c0 - smmulr(2d, s0)
@ - smmulr(2h, c0); cos1, sin1 = RotateQ30 by the step (64-bit sums).
@ Then its four lanes: sums.i += (a cos0 + b (-cos1) + 2^29) >> 30,
@ sums.q += (a (-sin0) + b sin1 + 2^29) >> 30, a = b = 0.
@ Registers: r1 count, r2 word, r3 step, r4 table, r12 pi Q29, lr last
@ (saved across the lanes); [sp] s1, s2, sums; phasors r8 cos0,
@ r11 -sin0, r5 -cos1, r6 sin1.
  .section .text.vlp_add_runs,"ax",%progbits
  .global vlp_add_runs
  .type vlp_add_runs, %function
  .thumb_func
  .p2align 2
vlp_add_runs:
  push {r4-r11, lr}
  sub sp, #12
  ldr r1, [r0, #12]
  ldr r2, [r0, #16]
  ldr r3, [r0, #20]
  stm sp, {r1, r2, r3}
  ldr r1, [r0, #24]
  ldr r4, [r0, #28]
  ldr lr, [r0, #0]
  ldr r2, [r0, #4]
  ldr r3, [r0, #8]
  movw r12, #:lower16:1686629713
  movt r12, #:upper16:1686629713
1:
  ldr r5, [r2], #4
  mul r5, r5, lr
  add.w r6, r5, #0x200000
  lsrs r6, r6, #22
  sub.w r5, r5, r6, lsl #22
  ldr.w r7, [r4, r6, lsl #2]
  add.w r6, r6, #256
  ubfx r6, r6, #0, #10
  ldr.w r8, [r4, r6, lsl #2]
  lsls r5, r5, #3
  smmulr r5, r5, r12
  smmulr r6, r5, r5
  lsls r5, r5, #1
  lsls r6, r6, #1
  smmulr r9, r5, r8
  smmulr r10, r6, r7
  smmulr r11, r5, r7
  smmulr r6, r6, r8
  add r7, r7, r9
  sub.w r7, r7, r10
  sub.w r8, r8, r11
  sub.w r8, r8, r6
  ldrd r9, r10, [r3], #8
  rsb r11, r7, #0
  mov.w r5, #0x20000000
  movs r6, #0
  smlal r5, r6, r8, r9
  smlal r5, r6, r11, r10
  lsrs r5, r5, #30
  orr.w r5, r5, r6, lsl #2
  rsbs r5, r5, #0
  mov.w r6, #0x20000000
  movs r0, #0
  smlal r6, r0, r7, r9
  smlal r6, r0, r8, r10
  lsrs r6, r6, #30
  orr.w r6, r6, r0, lsl #2
  stmdb sp!, {r1, r2, r3, r4, r12, lr}
  add r0, sp, #24
  ldm r0, {r1, r2, r3}
  @ one lane per pass (the emitter's 4 channels): the run rotated into its
  @ I and Q sums, then its two states back to rest
  .rept 4
  ldr r4, [r1]
  ldr r7, [r2]
  mov.w r9, #0x20000000
  mov.w r10, #0
  smlal r9, r10, r4, r8
  smlal r9, r10, r7, r5
  lsrs r9, r9, #30
  orr.w r9, r9, r10, lsl #2
  ldrd r12, lr, [r3]
  adds.w r12, r12, r9
  adc.w lr, lr, r10, asr #30
  strd r12, lr, [r3], #8
  mov.w r9, #0x20000000
  mov.w r10, #0
  smlal r9, r10, r4, r11
  smlal r9, r10, r7, r6
  lsrs r9, r9, #30
  orr.w r9, r9, r10, lsl #2
  ldrd r12, lr, [r3]
  adds.w r12, r12, r9
  adc.w lr, lr, r10, asr #30
  strd r12, lr, [r3], #8
  movs r4, #0
  str r4, [r1], #4
  str r4, [r2], #4
  .endr
  stm r0, {r1, r2, r3}
  ldmia sp!, {r1, r2, r3, r4, r12, lr}
  subs r1, #1
  bne 1b
  add sp, #12
  pop {r4-r11, pc}
  .size vlp_add_runs, .-vlp_add_runs

  vlp_resonator_function vlp_resonate_lanes1, 1
  vlp_resonator_function vlp_resonate_lanes2, 2
  vlp_resonator_function vlp_resonate_lanes3, 3
  vlp_resonator_function vlp_resonate_rows1_shift5, 1, 5
  vlp_resonator_function vlp_resonate_rows2_shift5, 2, 5
  vlp_resonator_function vlp_resonate_rows3_shift5, 3, 5
  vlp_resonator_function vlp_resonate_rows1_shift9, 1, 9
  vlp_resonator_function vlp_resonate_rows2_shift9, 2, 9
  vlp_resonator_function vlp_resonate_rows3_shift9, 3, 9
  vlp_resonator4_n2_function vlp_resonate_lanes4_n2, -1
  vlp_resonator4_n2_function vlp_resonate_rows4_n2_shift5, 5
  vlp_resonator4_n2_function vlp_resonate_rows4_n2_shift9, 9
)");
