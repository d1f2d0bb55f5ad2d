#include "vlp/cdma/pic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vlp/cdma/bpsk.h"
#include "vlp/cdma/kasami.h"

namespace vlp::cdma {
namespace {

// Four codes of the 8-bit set arriving with different delays and very
// different amplitudes on four channels: single-user despreading is biased by
// the cross-correlations (MAI); one PIC iteration removes most of it.
TEST(CdmaReceiverTest, PicReducesMultipleAccessInterference) {
  const auto set = KasamiSmallSet(8);
  const double f = 50e3, fs = 1e6;
  const size_t n = 255 * 20;
  std::vector<std::vector<double>> refs;
  for (int j = 0; j < 4; ++j) refs.push_back(BpskWaveform(set[j + 1], f, fs, n));
  const long delays[4] = {0, 7, 311, 2900};
  const double amp[4][4] = {{1.0, 0.5, 0.7, 0.4}, {1.5, 1.0, 0.8, 1.2}, {0.6, 0.9, 1.1, 0.5}, {1.4, 1.3, 0.5, 0.6}};
  std::vector<std::vector<double>> channels(4, std::vector<double>(n, 0.0));
  for (int j = 0; j < 4; ++j)
    for (int c = 0; c < 4; ++c)
      for (size_t l = 0; l < n; ++l) channels[c][(l + delays[j]) % n] += amp[j][c] * refs[j][l];

  CdmaReceiver rx(refs);
  const auto plain = rx.Despread(channels);
  const auto pic = rx.DespreadWithPic(channels, 1);
  double err_plain = 0.0, err_pic = 0.0;
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(plain[j].delay_samples, delays[j]);
    EXPECT_EQ(pic[j].delay_samples, delays[j]);
    for (int c = 0; c < 4; ++c) {
      err_plain = std::max(err_plain, std::fabs(plain[j].amplitude[c] - amp[j][c]));
      err_pic = std::max(err_pic, std::fabs(pic[j].amplitude[c] - amp[j][c]));
    }
  }
  EXPECT_GT(err_plain, 1e-3);           // MAI is really there
  EXPECT_LT(err_pic, err_plain / 10.0);  // and PIC removes most of it
  const auto pic3 = rx.DespreadWithPic(channels, 3);
  double err_pic3 = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int c = 0; c < 4; ++c) err_pic3 = std::max(err_pic3, std::fabs(pic3[j].amplitude[c] - amp[j][c]));
  EXPECT_LE(err_pic3, err_pic * 1.0001);
}

TEST(CdmaReceiverTest, SingleCodeAmplitudeIsExact) {
  const auto set = KasamiSmallSet(6);
  const size_t n = 63 * 20;
  auto ref = BpskWaveform(set[2], 50e3, 1e6, n);
  std::vector<std::vector<double>> ch(1, std::vector<double>(n));
  for (size_t l = 0; l < n; ++l) ch[0][(l + 123) % n] = 0.25 * ref[l];
  CdmaReceiver rx({ref});
  const auto e = rx.Despread(ch);
  EXPECT_EQ(e[0].delay_samples, 123);
  EXPECT_NEAR(e[0].amplitude[0], 0.25, 1e-12);
}

}  // namespace
}  // namespace vlp::cdma
