#include "vlp/boundaries/packet_link.h"

#include <gtest/gtest.h>

#include "vlp/common/data_dir.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace vlp::boundaries {
namespace {

TEST(PacketLink, QFunctionAndItsInverse) {
  EXPECT_DOUBLE_EQ(QFunction(0.0), 0.5);
  EXPECT_NEAR(QFunction(1.959963984540054), 0.025, 1e-15);
  EXPECT_NEAR(QFunction(-1.0), 1.0 - QFunction(1.0), 1e-15);
  for (double v = -5.0; v <= 7.5; v += 0.25) EXPECT_NEAR(InverseQFunction(QFunction(v)), v, 1e-9) << v;
  EXPECT_TRUE(std::isnan(InverseQFunction(0.0)));
  EXPECT_TRUE(std::isnan(InverseQFunction(1.0)));
}

TEST(PacketLink, DeliveryRatioAndRequiredErrorRateInvertEachOther) {
  for (int bits : {1, 4, 12, 32}) {
    for (double pdr : {0.5, 0.8, 0.99}) {
      const double ber = RequiredBitErrorRate(pdr, bits);
      EXPECT_NEAR(PacketDeliveryRatio(ber, bits), pdr, 1e-12);
      // The SNR that OOK needs for it gives exactly that BER back (eq. 9).
      EXPECT_NEAR(OokBitErrorRate(RequiredSnr(pdr, bits)), ber, 1e-9 * ber);
    }
  }
  // More bits per packet need a lower BER, so more SNR.
  EXPECT_GT(RequiredSnr(0.8, 12), RequiredSnr(0.8, 4));
  EXPECT_DOUBLE_EQ(PacketDeliveryRatio(0.0, 12), 1.0);
  // A delivery ratio a coin flip already gives needs no signal.
  EXPECT_EQ(RequiredSnr(0.5, 1), 0.0);
}

// The paper's own numbers (reference/seed002_headline_numbers.csv).
std::map<std::string, double> HeadlineNumbers() {
  const std::string path = vlp::DataPath("reference/seed002_headline_numbers.csv");
  std::ifstream in(path);
  std::map<std::string, double> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string name, value;
    std::getline(row, name, ',');
    std::getline(row, value, ',');
    out[name] = std::stod(value);
  }
  return out;
}

TEST(PacketLink, TableFourGivesThePapersNoiseAndSnr) {
  const auto paper = HeadlineNumbers();
  ASSERT_TRUE(paper.count("receiver_noise_variance")) << "seed002_headline_numbers.csv not found";
  // Table 4: v_n - v_f = 4.575 V, sigma_n = 281.28 mV, sigma_f = 175 mV at
  // Pr = 10.23 uW, responsivity 1 (Section 5.1).
  const double q = QFactor(4.575, 0.28128, 0.175);
  const double noise = NoiseVarianceFromQFactor(q, 1.0, 10.23e-6);
  EXPECT_NEAR(noise, paper.at("receiver_noise_variance"), 0.005 * paper.at("receiver_noise_variance"));
  // The same point's SNR (eq. 4) is Q^2: the paper's 20 dB.
  const double snr_db = 10 * std::log10(10.23e-6 * 10.23e-6 / noise);
  EXPECT_NEAR(snr_db, paper.at("snr_at_1m_on_axis"), 0.05);
  // And OOK's BER there is Q(Q) (eq. 9), eq. 7's value.
  EXPECT_NEAR(OokBitErrorRate(q * q), 0.5 * std::erfc(q / std::sqrt(2.0)), 1e-30);
}

}  // namespace
}  // namespace vlp::boundaries
