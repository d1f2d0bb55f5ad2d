// The Goertzel bank's resonate-rotate kernel for Cortex-M4 (DSP extension),
// part of vlp/boards/cortex_m/kernel_set.h. Resonators: the
// lanes of one channel in groups of up to three, each group a call of a
// hand-unrolled chunk (smmlar_resonate_rotate_kernel.cpp) with the three lanes'
// states and coefficients and the shared input sample in registers. Per
// sample and group: one LDR of x, then per lane SUB (x - s2), MLA (+ n s1)
// and SMMLAR (+ round(f s1 / 2^32)): 1 + 3 n instructions, 3.33 per lane
// step for a group of three (3.25 for four lanes of n = 2, see below).
// That is ResonatorStep (vlp/demod/resonate_rotate_kernel.h)
// in the same 32-bit arithmetic: the same bits (the fw-qemu tests compare
// with the host replay). Rotation: each run's result to absolute time and
// into the window sums (vlp_add_runs below, SMMULR and SMLAL pairs).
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

// The same over an int16 row (the statistics split's), x = row[t] 2^shift:
// LDRSH for LDR and RSB with the operand shifted for SUB, so the int32
// input pass goes. One function per group size and shift, for the shifts
// of 16-bit data (5) and a 12-bit ADC (9); RunsRows says which.
struct ResonatorRowGroupArgs {
  const int16_t* x;  // &row[0], samples 2 bytes apart
  uint32_t len;
  const int32_t* coefficient;
  int32_t* s1;
  int32_t* s2;
};

extern "C" {
void vlp_resonate_lanes1(const ResonatorGroupArgs* group);
void vlp_resonate_lanes2(const ResonatorGroupArgs* group);
void vlp_resonate_lanes3(const ResonatorGroupArgs* group);
void vlp_resonate_rows1_shift5(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows2_shift5(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows3_shift5(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows1_shift9(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows2_shift9(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows3_shift9(const ResonatorRowGroupArgs* group);
// Four lanes whose integer parts n are all 2 (40-110 kHz at 1 MS/s): n s1
// as an ADD with the operand shifted left by one, the same bits as MLA
// mod 2^32, and the freed coefficient registers carry a fourth lane (3.25
// instructions per lane step).
void vlp_resonate_lanes4_n2(const ResonatorGroupArgs* group);
void vlp_resonate_rows4_n2_shift5(const ResonatorRowGroupArgs* group);
void vlp_resonate_rows4_n2_shift9(const ResonatorRowGroupArgs* group);
}

// demod::PortableResonateRotateKernel::AddRuns in assembly (count >= 1):
// ChunkPhasorQ30's rounded products as SMMULR of operands scaled by 2 or 8
// (floor((2 d c + 2^31) / 2^32) = floor((d c + 2^30) / 2^31), all operands
// within int32), RotateQ30 and each lane's two 64-bit sums with SMLAL
// pairs, the states zeroed on the way: ~40 instructions an emitter plus 25
// a lane, against GCC's ~80 (it widens half_d2 to a 64x64 multiply) and 33.
struct RunRotationArgs {
  uint32_t last;
  const uint32_t* word;
  const nco::CosSin* step;
  int32_t* s1;
  int32_t* s2;
  demod::ChannelIq (*sums)[kChannels];
  uint32_t count;
  const int32_t* sine_table;  // nco::kSineTable.value, 1024 entries
};
extern "C" void vlp_add_runs(const RunRotationArgs* args);

struct SmmlarResonateRotateKernel {
  static constexpr uint32_t kMaxRun = demod::kGoertzelChunkFrames;  // the unrolled steps

  // lanes = emitters x 4 (the bank's): the groups are the same for every
  // channel, since a lane's coefficient is its emitter's.
  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    static constexpr GroupFunction<ResonatorGroupArgs> kOfSize[3] = {vlp_resonate_lanes1, vlp_resonate_lanes2,
                                                                    vlp_resonate_lanes3};
    GroupPlan<ResonatorGroupArgs> plan;
    plan.Make(coefficient, lanes / kChannels, kOfSize, vlp_resonate_lanes4_n2);
    while (len > 0) {
      const uint32_t here = len < kMaxRun ? len : kMaxRun;
      for (size_t c = 0; c < kChannels; ++c) {
        for (size_t g = 0; g < plan.count; ++g) {
          const size_t l = c + kChannels * plan.first[g];
          const ResonatorGroupArgs group{&input[0][c], here, coefficient + 2 * l, s1_state + l, s2_state + l};
          plan.function[g](&group);
        }
      }
      input += here;
      len -= here;
    }
  }

  static void AddRuns(uint32_t last, const uint32_t* word, const nco::CosSin* step, int32_t* s1, int32_t* s2,
                      demod::ChannelIq (*sums)[kChannels], size_t count) {
    static_assert(nco::kSineTableBits == 10, "vlp_add_runs indexes a 1024-entry table");
    static_assert(sizeof(demod::ChannelIq) == 16, "vlp_add_runs: {int64 i, q}");
    if (count == 0) return;
    const RunRotationArgs args{last, word, step, s1, s2, sums, static_cast<uint32_t>(count), nco::kSineTable.value};
    vlp_add_runs(&args);
  }

  template <class Args>
  using GroupFunction = void (*)(const Args*);

  // One channel's lanes cut into the groups the kernels take: four lanes
  // where four emitters in a row all have integer part 2, else up to three.
  template <class Args>
  struct GroupPlan {
    GroupFunction<Args> function[demod::kMaxEmitters];
    uint32_t first[demod::kMaxEmitters];  // the group's first emitter
    size_t count = 0;

    void Make(const int32_t* coefficient, size_t emitters, const GroupFunction<Args> (&of_size)[3],
              GroupFunction<Args> four_of_n2) {
      for (size_t k = 0; k < emitters;) {
        first[count] = static_cast<uint32_t>(k);
        if (emitters - k >= 4 && AllIntegersTwo(coefficient + 2 * kChannels * k)) {
          function[count++] = four_of_n2;
          k += 4;
          continue;
        }
        const size_t n = emitters - k >= 3 ? 3 : emitters - k;
        function[count++] = of_size[n - 1];
        k += n;
      }
    }
  };

  // Emitters k .. k + 3 (coefficient pairs 8 entries apart) all of integer
  // part 2: the four-lane kernels.
  static bool AllIntegersTwo(const int32_t* coefficient) {
    return coefficient[0] == 2 && coefficient[8] == 2 && coefficient[16] == 2 && coefficient[24] == 2;
  }

  static constexpr bool RunsRows(int shift) { return shift == 5 || shift == 9; }

  // demod::PortableResonateRotateKernel::RunRows for RunsRows(shift); lanes as
  // for Run.
  static void RunRows(const int16_t* channel0, size_t stride, int shift, uint32_t len, const int32_t* coefficient,
                      int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    static constexpr GroupFunction<ResonatorRowGroupArgs> kShift5[3] = {
        vlp_resonate_rows1_shift5, vlp_resonate_rows2_shift5, vlp_resonate_rows3_shift5};
    static constexpr GroupFunction<ResonatorRowGroupArgs> kShift9[3] = {
        vlp_resonate_rows1_shift9, vlp_resonate_rows2_shift9, vlp_resonate_rows3_shift9};
    GroupPlan<ResonatorRowGroupArgs> plan;
    if (shift == 5) {
      plan.Make(coefficient, lanes / kChannels, kShift5, vlp_resonate_rows4_n2_shift5);
    } else {
      plan.Make(coefficient, lanes / kChannels, kShift9, vlp_resonate_rows4_n2_shift9);
    }
    while (len > 0) {
      const uint32_t here = len < kMaxRun ? len : kMaxRun;
      for (size_t c = 0; c < kChannels; ++c) {
        for (size_t g = 0; g < plan.count; ++g) {
          const size_t l = c + kChannels * plan.first[g];
          const ResonatorRowGroupArgs group{channel0 + c * stride, here, coefficient + 2 * l, s1_state + l,
                                            s2_state + l};
          plan.function[g](&group);
        }
      }
      channel0 += here;
      len -= here;
    }
  }
};

}  // namespace vlp::firmware
