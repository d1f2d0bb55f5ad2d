// The resonator steps of SmlalResonatorKernel (smlal_resonator_kernel.h):
// vlp_resonate_lanes{1,2,3}, one function per group size, each a chunk's
// 96 steps unrolled with the lanes' states, coefficients and the shared
// input in registers (3 lanes: 3 x 4 + x + pointer = r0-r12, lr).
//
// Step t (even): B = x - B; B += n * A (MLA); B += (f * A + 2^31) >> 32 (SMMLAR)
// for each lane, where A = s[t-1], B = s[t-2] become B = s[t], A = s[t-1];
// odd steps swap the roles. All in 32-bit arithmetic mod 2^32: the
// portable kernel's ResonatorStep (vlp/demod/goertzel_bank.h).
//
// A group of len < 96 samples enters the unrolled code at step j = 96 - len
// (every step is 4 + 12 n bytes of 32-bit instructions): the input pointer
// moves back by j frames, and for odd j the states start in swapped roles,
// so the last step (odd) always leaves s[len-1] in A and s[len-2] in B.
asm(R"(
  .syntax unified
  .thumb

@ One lane's step: \b = \x - \b + \k * \a + ((\f * \a + 2^31) >> 32)
.macro vlp_lane_step x, a, b, k, f
  sub.w \b, \x, \b
  mla \b, \k, \a, \b
  smmlar \b, \f, \a, \b
.endm

@ One sample for n lanes; parity 0: B (r3, r5, r7) from A (r2, r4, r6).
.macro vlp_sample n, parity
  ldr.w r12, [r0, #(16 * vlp_t)]
  .if \parity == 0
    vlp_lane_step r12, r2, r3, r8, r9
    .if \n >= 2
      vlp_lane_step r12, r4, r5, r10, r11
    .endif
    .if \n >= 3
      vlp_lane_step r12, r6, r7, lr, r1
    .endif
  .else
    vlp_lane_step r12, r3, r2, r8, r9
    .if \n >= 2
      vlp_lane_step r12, r5, r4, r10, r11
    .endif
    .if \n >= 3
      vlp_lane_step r12, r7, r6, lr, r1
    .endif
  .endif
  .set vlp_t, vlp_t + 1
.endm

@ void name(const ResonatorGroupArgs* g r0): {x, len <= 96, coefficient, s1, s2}
@ lanes i < n: x[16 t] bytes, coefficient pair at 32 i, states at 16 i.
.macro vlp_resonator_function name, n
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
  rsb r12, r12, #96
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
  sub.w r0, r0, r12, lsl #4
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
  .rept 48
    vlp_sample \n, 0
    vlp_sample \n, 1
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

  vlp_resonator_function vlp_resonate_lanes1, 1
  vlp_resonator_function vlp_resonate_lanes2, 2
  vlp_resonator_function vlp_resonate_lanes3, 3
)");
