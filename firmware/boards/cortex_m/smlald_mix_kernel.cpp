// vlp_smlald_mix_aligned(x, cos, sin, quads, sums): sums[0] = sum x*cos,
// sums[1] = sum x*sin over 4*quads samples; all pointers word-aligned,
// quads >= 1. Every general register but sp/pc is in use.
asm(R"(
  .syntax unified
  .thumb
  .section .text.vlp_smlald_mix_aligned,"ax",%progbits
  .global vlp_smlald_mix_aligned
  .type vlp_smlald_mix_aligned, %function
  .thumb_func
vlp_smlald_mix_aligned:
  push {r4-r11, lr}
  movs r4, #0
  movs r5, #0
  movs r6, #0
  movs r7, #0
1:
  ldm r0!, {r8, r9}
  ldm r1!, {r10, r11}
  ldm r2!, {r12, lr}
  smlald r4, r5, r8, r10
  smlald r6, r7, r8, r12
  smlald r4, r5, r9, r11
  smlald r6, r7, r9, lr
  subs r3, r3, #1
  bne 1b
  ldr r0, [sp, #36]
  strd r4, r5, [r0]
  strd r6, r7, [r0, #8]
  pop {r4-r11, pc}
  .size vlp_smlald_mix_aligned, .-vlp_smlald_mix_aligned
)");
