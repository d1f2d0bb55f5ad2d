// FDMA Goertzel bank: K emitters x 4 channels. Same interface and
// WindowResult as the IQ bank.
//
// The resonator runs over runs of up to kGoertzelChunkFrames = 96 samples
// (chunks aligned to the window start, the last one shorter; a chunk is cut
// into runs as short as 63 where the int32 headroom needs it, see below) and
// restarts for each, so its state stays in 32 bits: per step one 32x32 multiply-accumulate of
// the coefficient's integer part and one rounded high-word multiply of its
// fraction (MLA + SMMLAR on the Cortex-M4, vector lanes on the host). Each
// run's result, rotated to absolute time,
//   Z' e^{-jw(t0+L-1)} = s[L-1] e^{-jw(t0+L-1)} - s[L-2] e^{-jw(t0+L)},
// is added to the window with the exact NCO phasor of t0+L-1 and that
// phasor rotated on by w.
//
// Formats (docs/fixed-point.md):
//   input    x 2^F, F = 20 - bits(max |rail| - 1), so |x| 2^F <= 2^20: 5 for
//            16-bit input, 9 for a 12-bit ADC; Z's scale is 2^F
//            (WindowResult::reference_scale). The feedback's rounding acts
//            as input noise of 0.29 * 2^-F LSB rms.
//   2cos(w)  a = n + f 2^-32: integer n in [-2, 2], Q32 fraction f in
//            [-2^31, 2^31), |a - 2cos w| <= 2^-33 and |a| <= 2 exactly;
//            within a run its error moves the phase by < 96 * 2^-33 / sin w
//   step     s = x - s2 + n s1 + floor((f s1 + 2^31) / 2^32), mod 2^32
//   state    int32. Headroom: from rest, s[t] = sum_u (x[u] + e[u]) U_{t-u}(a/2)
//            with U the Chebyshev polynomials of the second kind and the
//            rounding |e| <= 1/2, so over a run of L samples
//              |s| <= (2^20 + 1/2) B(L),  B(L) = sum_{m<L} |U_m(a/2)|,
//            attained by x[u] = +-2^20 sign(U_{L-1-u}). Configure takes for
//            every emitter the longest L <= 96 with (2^20 + 1/2) B(L) < 2^31
//            (B evaluated in double, 1e-9 margin), the shortest of them for
//            the bank. |U_m| <= m+1 for |a| <= 2 gives B(63) <= 2016, so L >= 63
//            always (w near 0 or pi); at the 40-110 kHz emitters of 1 MS/s
//            captures B(96) <= 250 and L = 96. Tested at the worst-case input
//            for w = 0, pi and where L = 96 only just fits.
//            Intermediate sums may wrap; the result is exact mod 2^32.
//   run      s1 P0 - s2 P1 with Q30 phasors (|P| <= 2^30): |.| < 2^62,
//            rounded to 2^F units
//   window Z int64 (|Z| <= 2^(15+F) N < 2^40)
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/front_end.h"
#include "vlp/demod/kernel_policies.h"
#include "vlp/demod/resonate_rotate_kernel.h"
#include "vlp/demod/chunked_window_bank.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// The longest run (the bank's chunk), a multiple of 8 (the MCU's statistics
// pass takes 8 samples a turn). Longer runs fit the headroom at most
// frequencies but raise the feedback rounding's error at -60 dBFS (128:
// 1.2e-4 of |Z| at N = 1000, beyond the 1e-4 of tests/core/demod).
inline constexpr uint32_t kGoertzelChunkFrames = 96;
// |input| <= 2^kGoertzelInputBits.
inline constexpr int kGoertzelInputBits = 20;

// 2cos(w) = integer + fraction * 2^-32 (see the formats above).
struct ResonatorCoefficient {
  int32_t integer;
  int32_t fraction_q32;
};

// The coefficient of a frequency word, from double precision (+ - * / only,
// so it is the same on every target).
constexpr ResonatorCoefficient MakeResonatorCoefficient(uint32_t word) {
  // cos(w) = sin(w + pi/2), from the NCO's double series.
  const double v = nco::detail::SinOfPhase(word + (uint32_t{1} << 30));
  const double a = 2.0 * v;  // in [-2, 2]
  int32_t integer = a >= 0 ? static_cast<int32_t>(a + 0.5) : -static_cast<int32_t>(-a + 0.5);
  const double f = (a - integer) * 4294967296.0;  // exact difference; |f| <= 2^31
  int64_t fraction = f >= 0 ? static_cast<int64_t>(f + 0.5) : -static_cast<int64_t>(-f + 0.5);
  if (fraction >= (int64_t{1} << 31)) {  // a = n + 1/2 exactly: the same value as (n + 1) - 1/2
    integer += 1;
    fraction -= int64_t{1} << 32;
  }
  // |a| <= 2 holds for the result: n = 2 only with f <= 0, n = -2 only with f >= 0.
  return {integer, static_cast<int32_t>(fraction)};
}

// The longest run from rest, up to max_length, over which the state stays
// in int32 for every input |x| <= 2^20: (2^20 + 1/2) B(L) < 2^31 with
// B(L) = sum_{m<L} |U_m(a/2)| (the headroom proof above). Double arithmetic
// with + - * only, so every target picks the same length; the 1e-9 margin
// covers the recurrence's rounding (~1e-13 relative at 128 terms).
inline uint32_t HeadroomRunLength(ResonatorCoefficient c, uint32_t max_length) {
  const double a = static_cast<double>(c.integer) + static_cast<double>(c.fraction_q32) / 4294967296.0;
  const double limit = 2147483648.0 * (1 - 1e-9) / (1048576.0 + 0.5);
  double previous = 0, u = 1, b = 0;  // U_{m-1}, U_m, B(m)
  for (uint32_t length = 1; length <= max_length; ++length) {
    b += u < 0 ? -u : u;
    if (b >= limit) return length - 1;
    const double next = a * u - previous;
    previous = u;
    u = next;
  }
  return max_length;
}

template <class ResonateRotateKernel, class FrontEnd = PortableFrontEnd>
class BasicGoertzelBank : public ChunkedWindowBank<BasicGoertzelBank<ResonateRotateKernel, FrontEnd>,
                                                   kGoertzelChunkFrames, FrontEnd> {
  using Base = ChunkedWindowBank<BasicGoertzelBank<ResonateRotateKernel, FrontEnd>, kGoertzelChunkFrames, FrontEnd>;
  friend Base;
  static_assert(CheckResonateRotateKernel<ResonateRotateKernel>(),
                "the Goertzel bank's resonate-rotate kernel (kernel_policies.h)");

 public:
  using Base::kChunkFrames;
  static constexpr size_t kLanes = kMaxEmitters * kChannels;

  BasicGoertzelBank() = default;
  explicit BasicGoertzelBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    Base::ConfigureWindows(config);
    num_emitters_ = config.num_emitters;
    clip_low_ = config.clip_low;
    clip_high_ = config.clip_high;
    const uint32_t low = static_cast<uint32_t>(-static_cast<int32_t>(config.clip_low));
    const uint32_t high = static_cast<uint32_t>(config.clip_high < 0 ? 0 : config.clip_high);
    // Samples beyond the rails are held at the rail (and counted as
    // clipped), so the format follows the rails: |x| 2^F <= 2^20.
    uint32_t max_abs = low > high ? low : high;
    if (max_abs > 32768u) max_abs = 32768u;
    input_shift_ = kGoertzelInputBits - fixed::BitLength(max_abs > 0 ? max_abs - 1 : 0);
    if (input_shift_ > 14) input_shift_ = 14;
    run_length_ = kGoertzelChunkFrames;
    for (size_t k = 0; k < num_emitters_; ++k) {
      word_[k] = config.emitter[k].frequency_word;
      step_[k] = nco::PreciseCosSinQ30(word_[k]);
      const ResonatorCoefficient a = MakeResonatorCoefficient(word_[k]);
      const uint32_t fits = HeadroomRunLength(a, kGoertzelChunkFrames);
      if (fits < run_length_) run_length_ = fits;
      for (size_t c = 0; c < kChannels; ++c) {
        coefficient_[2 * (k * kChannels + c)] = a.integer;
        coefficient_[2 * (k * kChannels + c) + 1] = a.fraction_q32;
      }
    }
  }

  uint32_t reference_scale() const { return uint32_t{1} << input_shift_; }
  // The resonator's run length (63..96; see the headroom above).
  uint32_t run_length() const { return run_length_; }

 private:
  // The resonators' input for the open chunk; they run over it when it
  // closes. Untapered chunks (most): the statistics split's int16 rows,
  // written at the chunk position and held at the rails here where the
  // split counted clipped samples; the kernel scales them by 2^F. A chunk
  // with a tapered segment (or a kernel that cannot take rows at this F):
  // int32 input_, weighted and in Q(F).
  uint32_t MixSegment(const AdcFrame* frames, uint32_t len, const int32_t* weights, uint32_t chunk_position) {
    if (chunk_position == 0) rows_only_ = ResonateRotateKernel::RunsRows(input_shift_);
    int16_t* rows = &scratch_rows_[0][chunk_position];
    const uint32_t clipped = Base::SplitAndAccumulateStats(frames, len, rows, kScratchStride);
    if (clipped != 0) {
      for (size_t c = 0; c < kChannels; ++c) {
        int16_t* row = rows + c * kScratchStride;
        for (uint32_t t = 0; t < len; ++t) row[t] = static_cast<int16_t>(Clamp(row[t]));
      }
    }
    if (weights != nullptr && rows_only_) {
      RowsToInput(0, chunk_position);
      rows_only_ = false;
    }
    if (rows_only_) return clipped;
    int32_t (*input)[kChannels] = input_ + chunk_position;
    if (weights != nullptr) {
      // round(x w 2^F / 2^15) = (x w + 2^(14-F)) >> (15-F) for F <= 14;
      // |x w| < 2^30.
      const int down = 15 - input_shift_;
      const int32_t half = (int32_t{1} << down) >> 1;
      for (uint32_t t = 0; t < len; ++t) {
        const int32_t w = weights[t];
        for (size_t c = 0; c < kChannels; ++c) input[t][c] = (rows[c * kScratchStride + t] * w + half) >> down;
      }
    } else {
      RowsToInput(chunk_position, len);
    }
    return clipped;
  }

  // input_[t] = rows[t] 2^F for t in [begin, begin + len).
  void RowsToInput(uint32_t begin, uint32_t len) {
    const int32_t scale = int32_t{1} << input_shift_;
    for (uint32_t t = begin; t < begin + len; ++t) {
      for (size_t c = 0; c < kChannels; ++c) input_[t][c] = scratch_rows_[c][t] * scale;
    }
  }

  int32_t Clamp(int32_t v) const { return v < clip_low_ ? clip_low_ : (v > clip_high_ ? clip_high_ : v); }

  // The resonators from rest over each run of the chunk, then
  // Z += s[L-1] e^{-jw(t0+L-1)} - s[L-2] e^{-jw(t0+L)} for every lane, and
  // the states back to rest.
  void CloseChunk(uint32_t chunk_start, uint32_t chunk_length) {
    for (uint32_t done = 0; done < chunk_length; done += run_length_) {
      const uint32_t len = chunk_length - done < run_length_ ? chunk_length - done : run_length_;
      if (rows_only_) {
        ResonateRotateKernel::RunRows(&scratch_rows_[0][done], kScratchStride, input_shift_, len, coefficient_, s1_, s2_,
                                 num_emitters_ * kChannels);
      } else {
        ResonateRotateKernel::Run(input_ + done, len, coefficient_, s1_, s2_, num_emitters_ * kChannels);
      }
      AddRun(chunk_start + done + len);
    }
  }

  void AddRun(uint32_t end) {  // end: the run's last sample + 1, mod 2^32 as the phase
    ResonateRotateKernel::AddRuns(end - 1, word_, step_, s1_, s2_, Base::window_sums(), num_emitters_);
  }

  static constexpr size_t kScratchStride = kGoertzelChunkFrames;  // even: word-aligned rows

  size_t num_emitters_ = 0;
  int16_t clip_low_ = -32768;
  int16_t clip_high_ = 32767;
  int input_shift_ = 5;
  bool rows_only_ = true;  // the open chunk's input is scratch_rows_ alone
  uint32_t run_length_ = kGoertzelChunkFrames;
  uint32_t word_[kMaxEmitters] = {};
  nco::CosSin step_[kMaxEmitters] = {};  // e^{jw}, Q30 from double precision
  int32_t coefficient_[2 * kLanes] = {};  // per lane, so the kernel's loop is uniform
  int32_t s1_[kLanes] = {};  // at rest between chunks
  int32_t s2_[kLanes] = {};
  int32_t input_[kGoertzelChunkFrames][kChannels] = {};
  alignas(4) int16_t scratch_rows_[kChannels][kScratchStride] = {};  // the chunk's samples, by channel
};

// The bank with the portable kernel (what the host replay runs unless it
// picks a SIMD kernel).
using GoertzelBank = BasicGoertzelBank<PortableResonateRotateKernel>;

}  // namespace vlp::demod
