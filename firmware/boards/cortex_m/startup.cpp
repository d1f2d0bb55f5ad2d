// Reset for every Cortex-M4F board: enable the FPU (CP10/CP11 in CPACR)
// before any compiled code can touch a float register, copy .data, zero
// .bss, run static constructors, enter the firmware. The vector table is the
// board's (vectors.cpp), since interrupt lines differ per chip.
#include <stdint.h>

#include "firmware_main.h"

extern "C" {
extern uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

void ResetContinue();

// Naked: no prologue the compiler could fill with FP register saves.
__attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"   // SCB->CPACR
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"  // CP10, CP11: full access
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b ResetContinue\n");
}

__attribute__((noreturn, used)) void ResetContinue() {
  for (uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  vlp::firmware::FirmwareMain();
}

// Unexpected exception: stop where a debugger (or QEMU's gdb stub) sees it.
__attribute__((noreturn)) void DefaultHandler() {
  for (;;) asm volatile("bkpt #0");
}
}
