// The Cortex-M4 assembly kernels against the core's portable kernels, on
// pseudo-random inputs, on the real instruction set (QEMU; fw-qemu test
// firmware_qemu_kernels_match_portable): every output word must be equal.
// The end-to-end cases compare frames, whose resolution can hide a slip of
// one LSB in a few samples; this compares the kernels' own outputs.
// Exit status 0, or the first mismatch logged and status 1.
#include <stdint.h>
#include <string.h>

#include <initializer_list>

#include "board.h"
#include "firmware_main.h"
#include "text_format.h"
#include "vlp/boards/cortex_m/dsp_front_end.h"
#include "vlp/boards/cortex_m/smlald_mix_kernel.h"
#include "vlp/boards/cortex_m/smmlar_resonate_rotate_kernel.h"
#include "vlp/demod/front_end.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/mix_kernel.h"

namespace vlp::firmware {
namespace {

uint32_t rng_state = 0x9E3779B9u;
uint32_t Next() {  // xorshift32
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 17;
  rng_state ^= rng_state << 5;
  return rng_state;
}
int16_t RandomSample() { return static_cast<int16_t>(Next()); }

int failures = 0;
uint32_t comparisons = 0;
void Expect(bool ok, const char* what) {
  ++comparisons;
  if (ok) return;
  // Each kind of mismatch once.
  static const char* seen[8] = {};
  ++failures;
  for (const char*& s : seen) {
    if (s == what) return;
    if (s == nullptr) {
      s = what;
      TextLine line;
      line.Add("vlp-kernel-check: MISMATCH in ").Add(what);
      board::Log(line.c_str());
      return;
    }
  }
}

constexpr size_t kMaxFrames = 1024;
constexpr size_t kStride = kMaxFrames + 2;  // even: the assembly's rows

AdcFrame frames[kMaxFrames];
alignas(4) int16_t rows_asm[kChannels * kStride];
alignas(4) int16_t rows_portable[kChannels * kStride];
int32_t weights[kMaxFrames];

// The split with its clip count and moments, at both row alignments.
void CheckSplitAndStats() {
  const int16_t rails[][2] = {{-32768, 32767}, {-256, 255}, {-2048, 2047}};
  for (const auto& rail : rails) {
    for (uint32_t n : {1u, 2u, 3u, 7u, 8u, 9u, 17u, 96u, 511u, 1024u}) {
      for (uint32_t offset : {0u, 1u}) {
        if (offset + n > kMaxFrames) continue;
        for (uint32_t t = 0; t < n; ++t) {
          for (size_t c = 0; c < kChannels; ++c) {
            // Mostly within the rails, some at and beyond them.
            const uint32_t r = Next();
            frames[t].ch[c] = (r & 7u) == 0 ? ((r & 8u) ? rail[1] : rail[0]) : RandomSample();
          }
        }
        demod::ChannelStats s_asm[kChannels] = {}, s_portable[kChannels] = {};
        memset(rows_asm, 0, sizeof rows_asm);
        memset(rows_portable, 0, sizeof rows_portable);
        const uint32_t clipped_asm =
            DspFrontEnd::SplitAndAccumulate(frames, n, rows_asm + offset, kStride, rail[0], rail[1], s_asm);
        const uint32_t clipped_portable = demod::PortableFrontEnd::SplitAndAccumulate(
            frames, n, rows_portable + offset, kStride, rail[0], rail[1], s_portable);
        Expect(clipped_asm == clipped_portable, "split: clipped count");
        Expect(memcmp(rows_asm, rows_portable, sizeof rows_asm) == 0, "split: rows");
        for (size_t c = 0; c < kChannels; ++c) {
          Expect(s_asm[c].sum == s_portable[c].sum && s_asm[c].sum_sq == s_portable[c].sum_sq, "split: moments");
        }
      }
    }
  }
}

// The taper of a segment's rows.
void CheckTaperRows() {
  for (uint32_t n : {1u, 2u, 3u, 4u, 5u, 63u, 64u, 500u, 1023u}) {
    for (uint32_t offset : {0u, 1u}) {
      for (size_t i = 0; i < kChannels * kStride; ++i) rows_asm[i] = rows_portable[i] = RandomSample();
      for (uint32_t t = 0; t < n; ++t) weights[t] = static_cast<int32_t>(Next() % 32768u);
      weights[0] = 32767;
      DspFrontEnd::TaperRows(rows_asm + offset, kStride, weights, n);
      demod::TaperRows(rows_portable + offset, kStride, weights, n);
      Expect(memcmp(rows_asm, rows_portable, sizeof rows_asm) == 0, "taper rows");
    }
  }
}

// The IQ mix over every emitter of one row.
SmlaldMixKernel::Reference<kMaxFrames> references[demod::kMaxEmitters];
void CheckMix() {
  for (auto& ref : references) {
    for (uint32_t u = 0; u < kMaxFrames; ++u) ref.Set(u, RandomSample(), RandomSample());
  }
  for (size_t t = 0; t < kMaxFrames; ++t) rows_asm[t] = RandomSample();
  for (size_t emitters : {1u, 3u, 8u}) {
    for (uint32_t position : {0u, 1u, 2u, 3u, 517u}) {
      for (uint32_t n : {1u, 3u, 4u, 5u, 16u, 17u, 255u}) {
        // As in the bank: the row's sample for table position p is x[p] (x - p word-aligned).
        const int16_t* x = rows_asm + position;
        demod::DotPair partial[demod::kMaxEmitters * kChannels] = {};
        SmlaldMixKernel::MixEmitters(x, references, emitters, position, n, partial, kChannels);
        for (size_t k = 0; k < emitters; ++k) {
          const demod::DotPair d = demod::MixWithTable(x, references[k], position, n);
          Expect(partial[k * kChannels].with_cos == d.with_cos && partial[k * kChannels].with_sin == d.with_sin,
                 "mix");
        }
      }
    }
  }
}

// The Goertzel resonators (int32 frames and int16 rows) and the per-run rotation.
constexpr size_t kLanes = demod::kMaxEmitters * kChannels;
int32_t input[demod::kGoertzelChunkFrames][kChannels];
int32_t coefficient[2 * kLanes];
int32_t s1_asm[kLanes], s2_asm[kLanes], s1_portable[kLanes], s2_portable[kLanes];

void SetCoefficients(size_t emitters, bool all_n2) {
  for (size_t k = 0; k < emitters; ++k) {
    // 40-110 kHz of 1 MS/s (integer part 2) or anywhere below fs/2.
    const uint32_t word = all_n2 ? 171798692u + Next() % 300647710u : Next() % 0x7FFFFFFFu;
    const demod::ResonatorCoefficient a = demod::MakeResonatorCoefficient(word);
    for (size_t c = 0; c < kChannels; ++c) {
      coefficient[2 * (k * kChannels + c)] = a.integer;
      coefficient[2 * (k * kChannels + c) + 1] = a.fraction_q32;
    }
  }
}

void RandomStates(size_t lanes) {
  for (size_t l = 0; l < lanes; ++l) {
    s1_asm[l] = s1_portable[l] = static_cast<int32_t>(Next()) >> 8;
    s2_asm[l] = s2_portable[l] = static_cast<int32_t>(Next()) >> 8;
  }
}

bool StatesEqual(size_t lanes) {
  return memcmp(s1_asm, s1_portable, lanes * sizeof(int32_t)) == 0 &&
         memcmp(s2_asm, s2_portable, lanes * sizeof(int32_t)) == 0;
}

void CheckResonators() {
  for (size_t emitters : {1u, 2u, 3u, 4u, 5u, 8u}) {
    for (bool all_n2 : {true, false}) {
      const size_t lanes = emitters * kChannels;
      SetCoefficients(emitters, all_n2);
      for (uint32_t len : {1u, 2u, 5u, 63u, 95u, 96u}) {
        for (uint32_t t = 0; t < len; ++t) {
          for (size_t c = 0; c < kChannels; ++c) input[t][c] = static_cast<int32_t>(RandomSample()) * 32;
        }
        RandomStates(lanes);
        SmmlarResonateRotateKernel::Run(input, len, coefficient, s1_asm, s2_asm, lanes);
        demod::PortableResonateRotateKernel::Run(input, len, coefficient, s1_portable, s2_portable, lanes);
        Expect(StatesEqual(lanes), "resonator: int32 frames");
        for (int shift : {5, 9}) {
          for (size_t i = 0; i < kChannels * kStride; ++i) {
            rows_asm[i] = shift == 5 ? RandomSample() : static_cast<int16_t>(RandomSample() >> 4);
          }
          RandomStates(lanes);
          SmmlarResonateRotateKernel::RunRows(rows_asm, kStride, shift, len, coefficient, s1_asm, s2_asm, lanes);
          demod::PortableResonateRotateKernel::RunRows(rows_asm, kStride, shift, len, coefficient, s1_portable,
                                                  s2_portable, lanes);
          Expect(StatesEqual(lanes), "resonator: int16 rows");
        }
      }
      // The rotation of each run into the window's sums.
      uint32_t word[demod::kMaxEmitters];
      nco::CosSin step[demod::kMaxEmitters];
      for (size_t k = 0; k < emitters; ++k) {
        word[k] = Next();
        step[k] = nco::PreciseCosSinQ30(word[k]);
      }
      demod::ChannelIq sums_asm[demod::kMaxEmitters][kChannels] = {};
      demod::ChannelIq sums_portable[demod::kMaxEmitters][kChannels] = {};
      for (int run = 0; run < 5; ++run) {
        RandomStates(lanes);
        const uint32_t last = Next();
        SmmlarResonateRotateKernel::AddRuns(last, word, step, s1_asm, s2_asm, sums_asm, emitters);
        demod::PortableResonateRotateKernel::AddRuns(last, word, step, s1_portable, s2_portable, sums_portable, emitters);
        Expect(StatesEqual(lanes), "add runs: states back to rest");
      }
      Expect(memcmp(sums_asm, sums_portable, sizeof sums_asm) == 0, "add runs: sums");
      board::KickWatchdog();
    }
  }
}

}  // namespace

void FirmwareMain() {
  board::Init();
  CheckSplitAndStats();
  board::KickWatchdog();
  CheckTaperRows();
  CheckMix();
  board::KickWatchdog();
  CheckResonators();
  if (failures != 0) {
    board::Log("vlp-kernel-check: FAILED");
    board::Exit(1);
  }
  TextLine line;
  line.Add("vlp-kernel-check: every assembly kernel matches the portable one (").Add(comparisons).Add(" comparisons)");
  board::Log(line.c_str());
  board::Exit(0);
}

}  // namespace vlp::firmware
