// Streaming IQ demodulator: a new I/Q (and so amplitude) estimate every
// sample — the advantage the multiple-access paper gives IQ over
// integrate-and-dump. Per emitter and channel: mix with the NCO, then two
// cascaded one-pole low-pass filters, y += (u - y) >> k (time constant 2^k
// samples; -3 dB at about fs / (2 pi 2^k) per stage).
//
// Formats: mix product x * cos in Q15 (|.| < 2^30); filter state int64 with
// 16 extra fraction bits (|.| < 2^46), so k <= 20 loses nothing.
// The 2f image is attenuated by the two poles (about 40 dB per decade above
// the corner); choose 2^k >> fs / (2 pi * min spacing between emitters).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

class IqLowpassDemodulator {
 public:
  static constexpr int kFractionBits = 16;

  IqLowpassDemodulator() = default;
  IqLowpassDemodulator(const BankConfig& config, int shift) { Configure(config, shift); }

  void Configure(const BankConfig& config, int shift) {
    config_ = config;
    shift_ = shift;
    for (size_t k = 0; k < kMaxEmitters; ++k) nco_[k] = nco::Nco(config.emitter[k].frequency_word);
    for (auto& e : state_)
      for (auto& c : e) c = State{};
  }

  // One frame in; every estimate updated.
  void Step(const AdcFrame& frame) {
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      const nco::CosSin cs = nco_[k].Next();
      const int32_t rc = nco::RoundQ30ToQ15(cs.cos);
      const int32_t rs = nco::RoundQ30ToQ15(cs.sin);
      for (size_t c = 0; c < kChannels; ++c) {
        State& s = state_[k][c];
        // Z = x e^{-j w t}: I = x cos, Q = -x sin.
        const int64_t ui = static_cast<int64_t>(frame.ch[c] * rc) * (1 << kFractionBits);
        const int64_t uq = -static_cast<int64_t>(frame.ch[c] * rs) * (1 << kFractionBits);
        s.i1 += (ui - s.i1) >> shift_;
        s.q1 += (uq - s.q1) >> shift_;
        s.i2 += (s.i1 - s.i2) >> shift_;
        s.q2 += (s.q1 - s.q2) >> shift_;
      }
    }
  }

  void Process(const AdcFrame* frames, size_t n) {
    for (size_t t = 0; t < n; ++t) Step(frames[t]);
  }

  // Current estimate of emitter k, channel c: I, Q of A/2 e^{j phi} scaled by
  // 32767 * 2^kFractionBits; amplitude in LSB peak = 2 |(I, Q)| / that scale.
  int64_t i(size_t k, size_t c) const { return state_[k][c].i2; }
  int64_t q(size_t k, size_t c) const { return state_[k][c].q2; }
  static constexpr double Scale() { return 32767.0 * (1 << kFractionBits); }

 private:
  struct State {
    int64_t i1 = 0, q1 = 0, i2 = 0, q2 = 0;
  };
  BankConfig config_{};
  int shift_ = 10;
  nco::Nco nco_[kMaxEmitters];
  State state_[kMaxEmitters][kChannels];
};

}  // namespace vlp::demod
