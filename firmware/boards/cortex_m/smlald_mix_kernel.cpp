// SmlaldMixKernel's loop (smlald_mix_kernel.h).
//
// vlp_smlald_mix_emitters(x, ref, quads, emitters; stack: reference_bytes,
// partial, partial_bytes): per emitter, sum x*cos and sum x*sin over 4*quads
// samples (16 per pass of the main loop: per 4 samples an LDM of x, an LDM of
// {cos, cos, sin, sin} pairs and four SMLALDs), added to that emitter's
// partial {int64 cos, int64 sin}. r0-r3 are kept on the
// stack ([sp] x, [sp+4] this emitter's table, [sp+8] quads, [sp+12]
// emitters left); the stack arguments are at [sp+52..60], and the partial
// pointer slot is advanced in place (the callee's to use).
#include "vlp/boards/cortex_m/smlald_mix_kernel.h"

#include <stddef.h>

// The layouts the assembly reads at fixed offsets: a change on the C++ side
// must fail to build.
namespace vlp::firmware {
static_assert(sizeof(demod::DotPair) == 16 && offsetof(demod::DotPair, with_cos) == 0 &&
                  offsetof(demod::DotPair, with_sin) == 8,
              "partial {int64 cos at #0, int64 sin at #8}");
static_assert(demod::PairedReferenceTable<8>::CosIndex(2) == 4 && demod::PairedReferenceTable<8>::CosIndex(3) == 5,
              "one LDM of 4 words = {cos u, cos u+1, sin u, sin u+1}");
static_assert(offsetof(demod::PairedReferenceTable<8>, v) == 0 && sizeof(demod::PairedReferenceTable<8>) == 32,
              "a table is its int16 pairs alone (the next emitter's is reference_bytes on)");
}  // namespace vlp::firmware

asm(R"(
  .syntax unified
  .thumb
  .section .text.vlp_smlald_mix_emitters,"ax",%progbits
  .global vlp_smlald_mix_emitters
  .type vlp_smlald_mix_emitters, %function
  .thumb_func
vlp_smlald_mix_emitters:
  push {r0-r11, lr}
5:
  ldrd r0, r1, [sp]
  ldr r2, [sp, #8]
  movs r4, #0
  movs r5, #0
  movs r6, #0
  movs r7, #0
  and r3, r2, #3
  lsrs r2, r2, #2
  beq 2f
1:
  .rept 4
  ldm r0!, {r8, r9}
  ldm r1!, {r10, r11, r12, lr}
  smlald r4, r5, r8, r10
  smlald r6, r7, r8, r11
  smlald r4, r5, r9, r12
  smlald r6, r7, r9, lr
  .endr
  subs r2, r2, #1
  bne 1b
2:
  cbz r3, 4f
3:
  ldm r0!, {r8, r9}
  ldm r1!, {r10, r11, r12, lr}
  smlald r4, r5, r8, r10
  smlald r6, r7, r8, r11
  smlald r4, r5, r9, r12
  smlald r6, r7, r9, lr
  subs r3, r3, #1
  bne 3b
4:
  ldr r3, [sp, #56]
  ldrd r8, r9, [r3]
  adds r8, r8, r4
  adc.w r9, r9, r5
  strd r8, r9, [r3]
  ldrd r8, r9, [r3, #8]
  adds r8, r8, r6
  adc.w r9, r9, r7
  strd r8, r9, [r3, #8]
  ldr r2, [sp, #60]
  add r3, r3, r2
  str r3, [sp, #56]
  ldr r1, [sp, #4]
  ldr r2, [sp, #52]
  add r1, r1, r2
  str r1, [sp, #4]
  ldr r3, [sp, #12]
  subs r3, r3, #1
  str r3, [sp, #12]
  bne 5b
  add sp, sp, #16
  pop {r4-r11, pc}
  .size vlp_smlald_mix_emitters, .-vlp_smlald_mix_emitters
)");
