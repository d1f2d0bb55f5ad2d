// Core peripherals shared by every Cortex-M4 (ARMv7-M architecture manual).
#pragma once

#include <stdint.h>

namespace vlp::firmware::cortex_m {

inline volatile uint32_t& Reg(uintptr_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

// SysTick
inline constexpr uintptr_t kSysTickCtrl = 0xE000E010, kSysTickLoad = 0xE000E014, kSysTickVal = 0xE000E018;
// NVIC
inline constexpr uintptr_t kNvicIser = 0xE000E100, kNvicIspr = 0xE000E200, kNvicIpr = 0xE000E400;
// SCB
inline constexpr uintptr_t kScbIcsr = 0xE000ED04, kScbAircr = 0xE000ED0C, kScbDemcr = 0xE000EDFC;
inline constexpr uint32_t kIcsrPendStSet = 1u << 26;
// DWT cycle counter
inline constexpr uintptr_t kDwtCtrl = 0xE0001000, kDwtCyccnt = 0xE0001004;

inline void EnableIrq(unsigned irq) { Reg(kNvicIser + 4 * (irq / 32)) = 1u << (irq % 32); }
// Sets the line pending: its handler runs as if the peripheral had asked.
inline void PendIrq(unsigned irq) { Reg(kNvicIspr + 4 * (irq / 32)) = 1u << (irq % 32); }
inline void SetIrqPriority(unsigned irq, uint8_t priority) {
  *reinterpret_cast<volatile uint8_t*>(kNvicIpr + irq) = priority;
}
inline void DisableInterrupts() { asm volatile("cpsid i" ::: "memory"); }
inline void EnableInterrupts() { asm volatile("cpsie i" ::: "memory"); }
inline void WaitForInterrupt() { asm volatile("dsb\n wfi" ::: "memory"); }

// Sleeps until an interrupt unless *flag is already set; clears it. WFI with
// interrupts masked still wakes on a pending one, so no event is missed.
inline void SleepUntil(volatile bool& flag) {
  DisableInterrupts();
  if (!flag) WaitForInterrupt();
  flag = false;
  EnableInterrupts();
}

[[noreturn]] inline void SystemReset() {
  Reg(kScbAircr) = (0x05FAu << 16) | (1u << 2);  // VECTKEY | SYSRESETREQ
  for (;;) {
  }
}

}  // namespace vlp::firmware::cortex_m
