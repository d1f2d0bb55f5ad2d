// ARM semihosting (QEMU -semihosting-config enable=on,target=native): host
// files, the command line (-append) and the exit status.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::firmware::semihosting {

inline int32_t Call(uint32_t op, const void* args) {
  register uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = args;
  asm volatile("bkpt #0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<int32_t>(r0);
}

enum : uint32_t {
  kOpen = 0x01, kClose = 0x02, kWrite0 = 0x04, kRead = 0x06, kFlen = 0x0C,
  kGetCmdline = 0x15, kExit = 0x18, kExitExtended = 0x20,
};

inline size_t Length(const char* s) {
  size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

// Returns a handle, or -1.
inline int32_t Open(const char* path, uint32_t mode /* 1 = "rb" */) {
  const uint32_t args[3] = {reinterpret_cast<uint32_t>(path), mode, static_cast<uint32_t>(Length(path))};
  return Call(kOpen, args);
}
inline int32_t FileLength(int32_t handle) {
  const uint32_t args[1] = {static_cast<uint32_t>(handle)};
  return Call(kFlen, args);
}
// Returns the bytes read.
inline size_t Read(int32_t handle, void* buffer, size_t n) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buffer), n};
  return n - static_cast<size_t>(Call(kRead, args));
}
inline void Close(int32_t handle) {
  const uint32_t args[1] = {static_cast<uint32_t>(handle)};
  Call(kClose, args);
}
inline void Write0(const char* text) { Call(kWrite0, text); }

inline bool CommandLine(char* buffer, size_t capacity) {
  uint32_t args[2] = {reinterpret_cast<uint32_t>(buffer), capacity};
  return Call(kGetCmdline, args) == 0;
}

[[noreturn]] inline void Exit(int status) {
  const uint32_t args[2] = {0x20026 /* ADP_Stopped_ApplicationExit */, static_cast<uint32_t>(status)};
  Call(kExitExtended, args);
  for (;;) {
  }
}

}  // namespace vlp::firmware::semihosting
