// The Goertzel bank's resonator kernel for Cortex-M4: one lane (emitter x
// channel) at a time with its state in registers, two steps per turn so the
// two states swap roles instead of moving. Per step: SMLAL of c * s1 onto a
// preloaded 2^29 (the rounding), then s = (x - s2) + (lo >> 30) + (hi << 2),
// which is the portable kernel's int32((c s1 + 2^29) >> 30) + x - s2 in the
// same 32-bit arithmetic: the same bits (the fw-qemu tests compare with the
// host replay).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/ring/adc_frame.h"

namespace vlp::firmware {

struct SmlalResonatorKernel {
  static int32_t Step(int32_t x, int32_t c, int32_t s1, int32_t s2) {
    uint32_t lo = uint32_t{1} << 29;
    int32_t hi = 0;
    asm("smlal %0, %1, %2, %3" : "+r"(lo), "+r"(hi) : "r"(c), "r"(s1));
    return static_cast<int32_t>(static_cast<uint32_t>(x) - static_cast<uint32_t>(s2) + (lo >> 30) +
                                (static_cast<uint32_t>(hi) << 2));
  }

  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    for (size_t l = 0; l < lanes; ++l) {
      const int32_t* x = &input[0][l % kChannels];
      const int32_t c = coefficient[l];
      int32_t a = s1_state[l];  // s[t-1]
      int32_t b = s2_state[l];  // s[t-2]
      uint32_t t = 0;
      for (; t + 2 <= len; t += 2) {
        b = Step(x[kChannels * t], c, a, b);      // b = s[t]
        a = Step(x[kChannels * (t + 1)], c, b, a);  // a = s[t+1]
      }
      if (t < len) {
        const int32_t s = Step(x[kChannels * t], c, a, b);
        b = a;
        a = s;
      }
      s1_state[l] = a;
      s2_state[l] = b;
    }
  }
};

}  // namespace vlp::firmware
