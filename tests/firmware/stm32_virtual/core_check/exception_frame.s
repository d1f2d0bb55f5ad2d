@ The virtual core's exception entry and return (core_exception_test.py):
@ an interrupt taken with CONTROL.FPCA set and SP 4 bytes off 8-byte
@ alignment; the handler clobbers caller-saved core and FP registers.
.syntax unified
.cpu cortex-m4
.fpu fpv4-sp-d16
.thumb
.section .isr_vector, "a"
.word 0x20001000
.word reset + 1
.rept 14
.word fault + 1
.endr
.word handler + 1     @ IRQ 0
.text
.thumb_func
reset:
  ldr r0, =0xE000ED88     @ CPACR: CP10/CP11
  ldr r1, [r0]
  orr r1, r1, #(0xF << 20)
  str r1, [r0]
  dsb
  isb
  ldr r0, =0x3f800000     @ s0 = 1.0 (FPCA set)
  vmov s0, r0
  vmov s15, r0
  sub sp, sp, #4          @ SP not 8-aligned: the frame realigns
  ldr r4, =0xE000E100     @ NVIC ISER0: IRQ 0
  movs r1, #1
  str r1, [r4]
  ldr r4, =0xE000E200     @ ISPR0: pend IRQ 0
  movs r2, #0x11
  movs r3, #0x22
  str r1, [r4]
  nop
  nop
  nop
spin:
  ldr r5, =0x20000100
  ldr r6, [r5]
  cmp r6, #0
  beq spin
  @ after the handler: r2, r3, s0, s15, sp must be as before
  mov r7, sp
  vmov r8, s0
  vmov r9, s15
  ldr r5, =0x20000104
  stmia r5, {r2, r3, r7, r8, r9}
  ldr r5, =0x20000200
  movs r6, #1
  str r6, [r5]
done:
  b done
.thumb_func
handler:
  mrs r1, control         @ FPCA clear on entry (an FP instruction sets it again)
  ldr r0, =0x20000120
  str r1, [r0]
  str lr, [r0, #4]        @ EXC_RETURN
  ldr r0, =0x40000000     @ clobber caller-saved FP and core registers
  vmov s0, r0
  vmov s15, r0
  movs r2, #0
  movs r3, #0
  ldr r0, =0x20000100
  movs r1, #1
  str r1, [r0]
  bx lr
.thumb_func
fault:
  bkpt #0
.ltorg
