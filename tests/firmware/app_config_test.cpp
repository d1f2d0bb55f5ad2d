#include "app_config.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include "vlp/nco/nco.h"

namespace vlp::firmware {
namespace {

TEST(AppConfig, ParsesEveryKey) {
  AppConfig c;
  const char* error = nullptr;
  ASSERT_TRUE(ParseAppConfig(
      " method=goertzel fs=250000  window=5000 taper=0.25 emitter=3:6000.125 emitter=4:8000 psd_x_mm=10.5 "
      "psd_y_mm=8 capture=/tmp/a.wav out=/tmp/o.bin dma_rate_percent=400 link_bytes_per_block=9 "
      "config_every=3 can=classic estimator=magnitude min_snr_db=-3.5 min_amplitude_lsb=2.5 adc_bits=12\n",
      c, &error)) << error;
  EXPECT_EQ(c.method, config::Method::kGoertzel);
  EXPECT_EQ(c.sample_rate_hz, 250000u);
  EXPECT_EQ(c.window_samples, 5000u);
  EXPECT_EQ(c.taper_permille, 250u);
  ASSERT_EQ(c.num_emitters, 2);
  EXPECT_EQ(c.emitter[0].id, 3);
  EXPECT_EQ(c.emitter[0].frequency_mhz, 6000125u);
  EXPECT_EQ(c.emitter[1].frequency_mhz, 8000000u);
  EXPECT_EQ(c.psd_x_nm, 10500000u);
  EXPECT_EQ(c.psd_y_nm, 8000000u);
  EXPECT_EQ(c.estimator, impact::Estimator::kMagnitude);
  EXPECT_EQ(c.min_snr_cb, -350);
  EXPECT_EQ(c.min_amplitude_q8, 640u);
  EXPECT_EQ(c.adc_bits, 12);
  EXPECT_STREQ(c.capture, "/tmp/a.wav");
  EXPECT_STREQ(c.out, "/tmp/o.bin");
  EXPECT_EQ(c.dma_rate_percent, 400u);
  EXPECT_EQ(c.link_bytes_per_block, 9u);
  EXPECT_EQ(c.config_every, 3u);
  EXPECT_EQ(c.can, CanMode::kClassic);
}

TEST(AppConfig, RejectsBadWordsWithTheKey) {
  const char* bad[] = {"method=fft", "fs=0", "fs=1e6", "window=x", "emitter=1", "emitter=1:5.0001",
                       "emitter=70000:1", "taper=1.5", "estimator=peak", "min_snr_db=1.234", "method=cdma", "psd_mm=-1", "speed=3", "noequals", "can=maybe",
                       ("emitter=1:1 emitter=2:2 emitter=3:3 emitter=4:4 emitter=5:5 emitter=6:6 "
                        "emitter=7:7 emitter=8:8 emitter=9:9")};
  for (const char* text : bad) {
    AppConfig c;
    const char* error = nullptr;
    EXPECT_FALSE(ParseAppConfig(text, c, &error)) << text;
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(std::strncmp(error, "config: ", 8), 0) << error;
  }
}

TEST(AppConfig, FrequencyWordMatchesDoubleParsing) {
  AppConfig c;
  const char* error = nullptr;
  ASSERT_TRUE(ParseAppConfig("fs=1000000 emitter=1:50000.1 emitter=2:70000", c, &error));
  const ReceiverConfig r = MakeReceiverConfig(c);
  EXPECT_EQ(r.bank.emitter[0].frequency_word, nco::FrequencyWord(50000.1, 1e6));
  EXPECT_EQ(r.bank.emitter[1].frequency_word, nco::FrequencyWord(70000.0, 1e6));
  EXPECT_EQ(r.half_length_x_nm, 4500000);
  EXPECT_EQ(demod::Validate(r.bank), demod::ConfigStatus::kOk);
}

// The firmware applies the estimator and thresholds as replay does: through
// config::ToReceiverConfig.
TEST(AppConfig, EstimatorAndThresholdsReachTheReceiver) {
  AppConfig c;
  const char* error = nullptr;
  ASSERT_TRUE(ParseAppConfig("emitter=1:50000 estimator=magnitude min_snr_db=12.25 min_amplitude_lsb=0.5 adc_bits=12",
                             c, &error)) << error;
  const ReceiverConfig r = MakeReceiverConfig(c);
  EXPECT_EQ(r.estimator, impact::Estimator::kMagnitude);
  EXPECT_EQ(r.min_snr_cb, 1225);
  EXPECT_EQ(r.min_amplitude_q8, 128u);
  EXPECT_EQ(r.bank.clip_low, -2048);
  EXPECT_EQ(r.bank.clip_high, 2047);
}

// docs/receiver-toml.md's table of the board's words: each example parses
// (with an emitter, so the rest is valid too).
TEST(AppConfig, BoardWordsOfTheDocParse) {
  std::ifstream in(std::string(VLP_DOCS_DIR) + "/receiver-toml.md");
  ASSERT_TRUE(in);
  std::string line;
  while (std::getline(in, line) && line.rfind("<!-- board words", 0) != 0) {
  }
  int rows = 0;
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    if (rows++ < 2) continue;
    const size_t a = line.find('`', line.find('|', 1));
    const size_t b = line.find('`', a + 1);
    ASSERT_NE(b, std::string::npos) << line;
    const std::string word = line.substr(a + 1, b - a - 1);
    AppConfig c;
    const char* error = nullptr;
    EXPECT_TRUE(ParseAppConfig((word + " emitter=1:50000").c_str(), c, &error)) << word << ": " << error;
  }
  EXPECT_EQ(rows, 2 + 6);  // header, separator, and the six board words
}

}  // namespace
}  // namespace vlp::firmware
