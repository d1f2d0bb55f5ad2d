// The CMSDK APB peripherals of the MPS2 AN385/AN386 image (as QEMU models
// them): UART0, TIMER0, the watchdog; the system clock is 25 MHz.
#pragma once

#include <stdint.h>

namespace vlp::firmware::cmsdk {

inline constexpr uint32_t kSystemClockHz = 25000000;

struct Uart {
  uintptr_t base;
  volatile uint32_t& data() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x00); }
  volatile uint32_t& state() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x04); }
  volatile uint32_t& ctrl() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x08); }
  volatile uint32_t& bauddiv() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x10); }
  static constexpr uint32_t kStateTxFull = 1u << 0;
  static constexpr uint32_t kCtrlTxEnable = 1u << 0;
};
inline constexpr Uart kUart0{0x40004000};

struct Timer {
  uintptr_t base;
  volatile uint32_t& ctrl() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x00); }
  volatile uint32_t& value() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x04); }
  volatile uint32_t& reload() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x08); }
  volatile uint32_t& intclear() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x0C); }
  static constexpr uint32_t kCtrlEnable = 1u << 0, kCtrlIrqEnable = 1u << 3;
};
inline constexpr Timer kTimer0{0x40000000};
inline constexpr unsigned kTimer0Irq = 8;

struct Watchdog {
  uintptr_t base;
  volatile uint32_t& load() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x000); }
  volatile uint32_t& ctrl() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x008); }
  volatile uint32_t& intclr() const { return *reinterpret_cast<volatile uint32_t*>(base + 0x00C); }
  volatile uint32_t& lock() const { return *reinterpret_cast<volatile uint32_t*>(base + 0xC00); }
  static constexpr uint32_t kUnlock = 0x1ACCE551;
  static constexpr uint32_t kCtrlIntEnable = 1u << 0, kCtrlResetEnable = 1u << 1;
};
inline constexpr Watchdog kWatchdog{0x40008000};  // its interrupt is the NMI

}  // namespace vlp::firmware::cmsdk
