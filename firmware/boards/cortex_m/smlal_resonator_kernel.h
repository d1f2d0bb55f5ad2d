// The Goertzel bank's resonator kernel for Cortex-M4 (DSP extension): the
// lanes of one channel in groups of up to three, each group a call of a
// hand-unrolled chunk (smlal_resonator_kernel.cpp) with the three lanes'
// states and coefficients and the shared input sample in registers. Per
// sample and group: one LDR of x, then per lane SUB (x - s2), MLA (+ n s1)
// and SMMLAR (+ round(f s1 / 2^32)): 1 + 3 n instructions, 3.33 per lane
// step for a group of three. That is ResonatorStep (vlp/demod/goertzel_bank.h)
// in the same 32-bit arithmetic: the same bits (the fw-qemu tests compare
// with the host replay). The name is the earlier SMLAL kernel's, which
// board_mix_kernel.h refers to.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/goertzel_bank.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::firmware {

// One group of n lanes: they share x (one channel); lane i's coefficient
// pair is at coefficient + 8 i and its states at s1 + 4 i, s2 + 4 i (the
// next emitter's lane of the same channel).
struct ResonatorGroupArgs {
  const int32_t* x;  // &input[0][channel], frames 16 bytes apart
  uint32_t len;      // 0..kGoertzelChunkFrames
  const int32_t* coefficient;
  int32_t* s1;
  int32_t* s2;
};

extern "C" {
void vlp_resonate_lanes1(const ResonatorGroupArgs* group);
void vlp_resonate_lanes2(const ResonatorGroupArgs* group);
void vlp_resonate_lanes3(const ResonatorGroupArgs* group);
}

struct SmlalResonatorKernel {
  static constexpr uint32_t kMaxRun = demod::kGoertzelChunkFrames;  // the unrolled steps

  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    while (len > 0) {
      const uint32_t here = len < kMaxRun ? len : kMaxRun;
      for (size_t c = 0; c < kChannels && c < lanes; ++c) {
        const size_t count = (lanes - c + kChannels - 1) / kChannels;  // lanes c, c + 4, ...
        for (size_t i = 0; i < count;) {
          const size_t l = c + kChannels * i;
          const ResonatorGroupArgs group{&input[0][c], here, coefficient + 2 * l, s1_state + l, s2_state + l};
          const size_t n = count - i >= 3 ? 3 : count - i;
          if (n == 3) {
            vlp_resonate_lanes3(&group);
          } else if (n == 2) {
            vlp_resonate_lanes2(&group);
          } else {
            vlp_resonate_lanes1(&group);
          }
          i += n;
        }
      }
      input += here;
      len -= here;
    }
  }
};

}  // namespace vlp::firmware
