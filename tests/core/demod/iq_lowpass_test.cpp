#include "vlp/demod/iq_lowpass_demodulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_signal.h"
#include "support/demod_test_util.h"

namespace vlp::demod {
namespace {

double Amplitude(const IqLowpassDemodulator& d, size_t k, size_t c) {
  return 2 * std::hypot(double(d.i(k, c)), double(d.q(k, c))) / IqLowpassDemodulator::Scale();
}

TEST(IqLowpassDemodulator, GivesTheAmplitudeEverySampleAfterSettling) {
  const double fs = 1e6;
  test_support::SignalSpec s;
  s.tones = {test_support::UniformTone(50000, 3000, 0.2), test_support::UniformTone(70000, 1000, 1.0)};
  for (double& d : s.dc) d = 5000;
  const auto frames = test_support::MakeSignal(s, 40000);
  // 2^10-sample poles: the 20 kHz neighbour and DC sit ~2 decades above the
  // corner (155 Hz): -80 dB after two poles.
  IqLowpassDemodulator d(test_support::MakeBankConfig({50000, 70000}, fs, 1000), 10);
  d.Process(frames.data(), 20000);  // ~20 time constants
  // From then on every sample carries a valid estimate.
  for (size_t t = 20000; t < frames.size(); ++t) {
    d.Step(frames[t]);
    if (t % 997 != 0) continue;
    for (size_t c = 0; c < kChannels; ++c) {
      EXPECT_NEAR(Amplitude(d, 0, c) / 3000, 1.0, 2e-3) << t;
      EXPECT_NEAR(Amplitude(d, 1, c) / 1000, 1.0, 4e-3) << t;
    }
  }
}

TEST(IqLowpassDemodulator, FollowsAStepInAmplitude) {
  const double fs = 1e6;
  test_support::SignalSpec low, high;
  low.tones = {test_support::UniformTone(50000, 1000)};
  high.tones = {test_support::UniformTone(50000, 2000)};
  auto a = test_support::MakeSignal(low, 20000);
  const auto b = test_support::MakeSignal(high, 20000, 20000);
  a.insert(a.end(), b.begin(), b.end());
  IqLowpassDemodulator d(test_support::MakeBankConfig({50000}, fs, 1000), 8);
  d.Process(a.data(), 20000);
  EXPECT_NEAR(Amplitude(d, 0, 0), 1000, 5);
  d.Process(a.data() + 20000, 256);  // one time constant of each pole
  const double mid = Amplitude(d, 0, 0);
  EXPECT_GT(mid, 1100);
  EXPECT_LT(mid, 1900);
  d.Process(a.data() + 20256, 10000);
  EXPECT_NEAR(Amplitude(d, 0, 0), 2000, 10);
}

}  // namespace
}  // namespace vlp::demod
