#include "app_config.h"

#include <gtest/gtest.h>

#include <cstring>

#include "vlp/nco/nco.h"

namespace vlp::firmware {
namespace {

TEST(AppConfig, ParsesEveryKey) {
  AppConfig c;
  const char* error = nullptr;
  ASSERT_TRUE(ParseAppConfig(
      " method=goertzel fs=250000  window=5000 taper=0.25 emitter=3:6000.125 emitter=4:8000 psd_x_mm=10.5 "
      "psd_y_mm=8 capture=/tmp/a.wav out=/tmp/o.bin dma_rate_percent=400 link_bytes_per_block=9 "
      "config_every=3 can=classic\n",
      c, &error)) << error;
  EXPECT_EQ(c.method, protocol::Method::kGoertzel);
  EXPECT_EQ(c.sample_rate_hz, 250000u);
  EXPECT_EQ(c.window_samples, 5000u);
  EXPECT_EQ(c.taper_permille, 250u);
  ASSERT_EQ(c.num_emitters, 2);
  EXPECT_EQ(c.emitter_id[0], 3);
  EXPECT_EQ(c.emitter_frequency_mhz[0], 6000125u);
  EXPECT_EQ(c.emitter_frequency_mhz[1], 8000000u);
  EXPECT_EQ(c.psd_x_nm, 10500000);
  EXPECT_EQ(c.psd_y_nm, 8000000);
  EXPECT_STREQ(c.capture, "/tmp/a.wav");
  EXPECT_STREQ(c.out, "/tmp/o.bin");
  EXPECT_EQ(c.dma_rate_percent, 400u);
  EXPECT_EQ(c.link_bytes_per_block, 9u);
  EXPECT_EQ(c.config_every, 3u);
  EXPECT_EQ(c.can, CanMode::kClassic);
}

TEST(AppConfig, RejectsBadWordsWithTheKey) {
  const char* bad[] = {"method=fft", "fs=0", "fs=1e6", "window=x", "emitter=1", "emitter=1:5.0001",
                       "emitter=70000:1", "taper=1.5", "psd_mm=-1", "speed=3", "noequals", "can=maybe",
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

}  // namespace
}  // namespace vlp::firmware
