#include <gtest/gtest.h>

#include <cmath>

#include "vlp/common/error.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/sim/adc.h"
#include "vlp/sim/channel.h"
#include "vlp/sim/emitter.h"
#include "vlp/sim/first_order_filter.h"
#include "vlp/sim/gaussian_noise.h"
#include "vlp/sim/noise_level.h"
#include "vlp/sim/pin_cushion.h"

namespace vlp::sim {
namespace {

using vlp::geometry::kRadiansPerDegree;

TEST(PinCushionTest, SplitSumsToOneAndEquationsOneTwoInvertIt) {
  for (double x : {-4.0, -1.3, 0.0, 2.2, 4.5})
    for (double y : {-3.9, 0.0, 0.7, 4.4}) {
      double s[4];
      PinCushionSplit(x, y, 9.0, 9.0, s);
      EXPECT_NEAR(s[0] + s[1] + s[2] + s[3], 1.0, 1e-15);
      double xr, yr;
      ImpactFromCurrents(s, 9.0, 9.0, &xr, &yr);
      EXPECT_NEAR(xr, x, 1e-12);
      EXPECT_NEAR(yr, y, 1e-12);
    }
  double c[4];
  PinCushionSplit(4.5, 4.5, 9.0, 9.0, c);  // corner: everything on X2
  EXPECT_NEAR(c[kX2], 1.0, 1e-15);
}

TEST(ChannelTest, LineOfSightUsesThePinholeAndEquationOne) {
  Emitter e;
  e.position_mm = {1000.0, 0.0, 3000.0};
  Receiver rx;
  const geometry::Pose<double> pose{0, 0, 0, 0, 0, 0};
  const LosGeometry g = LineOfSight(e, rx, pose);
  ASSERT_TRUE(g.visible);
  EXPECT_NEAR(g.x_mm, -8.0 * 1000.0 / 3000.0, 1e-9);  // image inverted by the lens
  EXPECT_NEAR(g.y_mm, 0.0, 1e-12);
  const double angle = std::atan(1.0 / 3.0);
  EXPECT_NEAR(g.incidence_deg, angle / kRadiansPerDegree, 1e-9);
  EXPECT_NEAR(g.irradiance_deg, angle / kRadiansPerDegree, 1e-9);
  const double d2 = 1000.0 * 1000.0 + 3000.0 * 3000.0;
  EXPECT_NEAR(g.gain, 2.0 / (2 * M_PI * d2) * 28.0 * std::cos(angle) * std::cos(angle), 1e-15);
  e.position_mm = {3000.0, 0.0, 3000.0};  // images at -8 mm: off the 9 mm PSD
  EXPECT_FALSE(LineOfSight(e, rx, pose).visible);
}

TEST(ChannelTest, WallReflectionAddsWeakerSpotsElsewhere) {
  Emitter e;
  e.position_mm = {0.0, 0.0, 3000.0};
  Receiver rx;
  rx.intrinsics.f_mm = 3.0;  // wide field of view so the wall is seen
  Wall wall;
  wall.corner_mm = {1500.0, -1000.0, 0.0};
  wall.edge_u_mm = {0.0, 2000.0, 0.0};
  wall.edge_v_mm = {0.0, 0.0, 3000.0};
  const auto spots = Spots(e, rx, {0, 0, 0, 0, 0, 0}, wall);
  ASSERT_GT(spots.size(), 2u);
  double reflected = 0.0;
  for (size_t i = 1; i < spots.size(); ++i) {
    reflected += spots[i].power_w;
    EXPECT_LT(spots[i].x_mm, 0.0);  // wall at +x images at -x
  }
  EXPECT_GT(reflected, 0.0);
  EXPECT_LT(reflected, spots[0].power_w);
}

TEST(FirstOrderLowPassTest, GainMatchesTheFirstOrderResponse) {
  const double fs = 1e6, fc = 200e3;
  for (double f : {10e3, 50e3, 100e3}) {
    FirstOrderLowPass lp(fc, fs);
    double peak = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double y = lp.Step(std::sin(2 * M_PI * f * i / fs));
      if (i > 10000) peak = std::max(peak, std::fabs(y));
    }
    // bilinear-free pole matching: within 5% of the analogue response for f <= fs/10
    EXPECT_NEAR(peak, 1.0 / std::sqrt(1.0 + (f / fc) * (f / fc)), 0.05) << f;
  }
}

TEST(GaussianNoiseTest, CounterBasedStandardNormal) {
  CounterGaussian g(42, 3);
  const size_t n = 400000;
  std::vector<double> x(n);
  g.Fill(0, x.data(), n);
  double mean = 0, var = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.02);
  // Pure function of the index: any slice, any order.
  std::vector<double> part(7);
  g.Fill(1001, part.data(), 7);
  for (size_t i = 0; i < 7; ++i) EXPECT_EQ(part[i], x[1001 + i]);
  EXPECT_NE(CounterGaussian(42, 4)(5), x[5]);
}

TEST(NoiseLevelTest, NoisePowerWithinTwoPercentOfTheRequest) {
  // Appendix A: 57 dBHz over fs/2 = 500 kHz is 0 dB; 77 dBHz is 20 dB.
  const size_t n = 200000;
  std::vector<double> ch[4];
  const double share[4] = {0.1, 0.4, 0.2, 0.3};
  for (int c = 0; c < 4; ++c) {
    ch[c].resize(n);
    for (size_t i = 0; i < n; ++i) ch[c][i] = share[c] * std::sin(2 * M_PI * 0.05 * i);
  }
  const double* p[4] = {ch[0].data(), ch[1].data(), ch[2].data(), ch[3].data()};
  const double ps = TotalSignalPower(p, n);
  EXPECT_NEAR(ps, 0.5, 1e-6);  // sum of shares is 1
  for (double snr : {57.0, 77.0, 97.0}) {
    const double sigma = NoiseSigmaPerChannelDbHz(ps, snr, 500e3);
    double pn = 0.0;
    for (int c = 0; c < 4; ++c) {
      CounterGaussian g(7, c);
      for (size_t i = 0; i < n; ++i) {
        const double v = sigma * g(i);
        pn += v * v;
      }
    }
    pn /= n;  // total noise power over the four channels
    const double requested = ps / std::pow(10.0, (snr - 10 * std::log10(500e3)) / 10.0);
    EXPECT_NEAR(pn / requested, 1.0, 0.02) << snr;
  }
  EXPECT_NEAR(NoiseSigmaPerChannelDb(0.5, 20.0), std::sqrt(0.5 / 100.0 / 4.0), 1e-15);
}

TEST(AdcTest, QuantisesClipsAndCounts) {
  Adc adc(12, 4.0);
  EXPECT_EQ(adc.Convert(2.0), 0);                // mid-scale
  EXPECT_EQ(adc.Convert(adc.lsb()), -32752);     // code 1
  EXPECT_EQ(adc.Convert(4.0 - 2 * adc.lsb()), 32736);  // code 4094
  EXPECT_EQ(adc.clipped(), 0u);
  EXPECT_EQ(adc.Convert(0.0), -32768);           // zero input = code 0: at the rail
  EXPECT_EQ(adc.Convert(4.0 - adc.lsb()), 32752);  // top code 4095 << 4: at the rail
  EXPECT_EQ(adc.clipped(), 2u);
  EXPECT_EQ(adc.Convert(5.0), 32752);
  EXPECT_EQ(adc.Convert(-1.0), -32768);
  EXPECT_EQ(adc.Convert(1e300), 32752);
  EXPECT_EQ(adc.Convert(NAN), -32768);
  EXPECT_EQ(adc.clipped(), 6u);
  Adc full(16, 4.0);  // 16 bits: the rails are int16's
  EXPECT_EQ(full.Convert(9.0), 32767);
  EXPECT_EQ(full.Convert(-9.0), -32768);
  EXPECT_EQ(full.clipped(), 2u);
  EXPECT_NEAR(adc.ToInput(adc.Convert(1.2345)), 1.2345, adc.lsb() / 2 + 1e-12);
  EXPECT_THROW(Adc(17, 1.0), vlp::Error);
}

TEST(EmitterWaveformTest, SineClockOffsetAndKasami) {
  Emitter e;
  e.frequency_hz = 1000.0;
  e.clock_ppm = 100.0;
  EmitterWaveform w(e, 1);
  // After 1 s the emitter's clock is 100 us ahead: phase advanced by 0.1 cycle.
  EXPECT_NEAR(w.Value(1.0, 0), std::sin(2 * M_PI * 0.1), 1e-6);
  e.clock_ppm = 0;
  e.harmonics = {{2, 0.1}};
  EmitterWaveform h(e, 1);
  EXPECT_NEAR(h.Value(0.125e-3, 0), std::sin(M_PI / 4) + 0.1 * std::sin(M_PI / 2), 1e-12);
  e.harmonics.clear();
  e.modulation = Modulation::kKasami;
  e.kasami_bits = 4;
  e.kasami_index = 2;
  EmitterWaveform k(e, 1);
  ASSERT_EQ(k.chips().size(), 15u);
  EXPECT_NEAR(k.Value(3.25e-3, 0), k.chips()[3], 1e-9);  // quarter period of chip 3
  e.kasami_index = 4;  // the 4-bit small set holds indices 0..3
  EXPECT_THROW(EmitterWaveform(e, 1), vlp::Error);
}

}  // namespace
}  // namespace vlp::sim
