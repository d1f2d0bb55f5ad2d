#include "vlp/cdma/cdma_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vlp/cdma/bpsk.h"
#include "vlp/common/error.h"
#include "vlp/reference/impact_reference.h"

namespace vlp::cdma {
namespace {

// Three codes of the 10-bit set on one chip rate, each spot split over the
// anodes by the pin-cushion model, with a DC level, a lag of 0.7 samples and
// windows of a tenth of a code period (the code phase moves on per window):
// the bank gives back each spot's impact point.
TEST(CdmaBankTest, RecoversEachCodesImpactPointAcrossWindows) {
  const double fs = 1e6, f = 100e3, length = 9.0, lag_s = 0.7 / fs;
  const uint32_t n = 1023;
  const uint16_t index[3] = {1, 2, 5};
  const double spot[3][2] = {{1.5, -0.5}, {-2.0, 1.0}, {0.25, 3.0}};
  const double gain[3] = {3000, 1500, 800};  // LSB peak, very different
  dsp::HostBankConfig config;
  config.sample_rate_hz = fs;
  config.window_samples = n;
  for (uint16_t id = 1; id <= 3; ++id) config.emitters.push_back({id, f});
  CdmaCodes codes;
  codes.kasami_bits = 10;
  codes.kasami_index = {index[0], index[1], index[2]};
  CdmaBank bank(config, codes);

  const auto set = KasamiSmallSet(10);
  const size_t windows = 3;
  std::vector<AdcFrame> frames(windows * n);
  for (int j = 0; j < 3; ++j) {
    double share[kChannels];
    reference::CornerSplit(spot[j][0], spot[j][1], length, length, share);
    const std::vector<double> w = BpskWaveform(set[index[j]], f, fs, frames.size(), lag_s);
    for (size_t i = 0; i < frames.size(); ++i)
      for (size_t c = 0; c < kChannels; ++c) {
        const double v = frames[i].ch[c] + (j == 0 ? -20000.0 : 0.0) + gain[j] * share[c] * w[i];
        frames[i].ch[c] = static_cast<int16_t>(std::lround(v));
      }
  }
  size_t seen = 0;
  bank.Process(frames.data(), frames.size(), [&](const dsp::HostWindow& w) {
    EXPECT_EQ(w.window_index, seen);
    EXPECT_EQ(w.clipped_samples, 0u);
    for (size_t k = 0; k < 3; ++k) {
      const dsp::HostMeasurement m = dsp::MeasureEmitter(w, k, length, length);
      ASSERT_TRUE(m.valid);
      // int16 rounding of the weakest spot's 200 LSB anodes: a few um.
      EXPECT_NEAR(m.x_mm, spot[k][0], 0.01) << "window " << seen << " code " << k;
      EXPECT_NEAR(m.y_mm, spot[k][1], 0.01) << "window " << seen << " code " << k;
      EXPECT_NEAR(w.emitter[k].amplitude, gain[k], gain[k] * 0.01);
    }
    ++seen;
  });
  EXPECT_EQ(seen, windows);
}

TEST(CdmaBankTest, RefusesAnIndexBeyondTheSet) {
  dsp::HostBankConfig config;
  config.sample_rate_hz = 1e6;
  config.window_samples = 1023;
  config.emitters.push_back({1, 100e3});
  CdmaCodes codes;
  codes.kasami_bits = 4;
  codes.kasami_index = {4};  // the 4-bit set holds 4 codes
  EXPECT_THROW(CdmaBank(config, codes), Error);
}

}  // namespace
}  // namespace vlp::cdma
