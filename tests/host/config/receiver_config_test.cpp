#include <gtest/gtest.h>

#include "vlp/common/error.h"
#include "vlp/config/receiver_config.h"
#include "vlp/nco/nco.h"

namespace vlp::config {
namespace {

const char* kGood = R"(
sample_rate_hz = 1000000
window_samples = 10000
method = "goertzel"
impact_estimator = "magnitude"
min_snr_db = 12.5
[adc]
bits = 12
[psd]
length_x_mm = 9.0
length_y_mm = 10
[[emitter]]
id = 1
frequency_hz = 50000
[[emitter]]
id = 7
frequency_hz = 70000.5
)";

std::string ErrorOf(const std::string& text, double fs = 1e6) {
  try {
    BuildReceiverConfig(ParseReceiverConfig(text, "rx.toml"), fs);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ReceiverConfig, ParsesAndBuildsTheCoreConfig) {
  const ReceiverFile f = ParseReceiverConfig(kGood, "rx.toml");
  EXPECT_EQ(f.method, Method::kGoertzel);
  ASSERT_EQ(f.emitters.size(), 2u);
  EXPECT_EQ(f.emitters[1].id, 7);
  const ReceiverConfig c = BuildReceiverConfig(f, 1e6);
  EXPECT_EQ(c.bank.window_samples, 10000u);
  EXPECT_EQ(c.bank.num_emitters, 2);
  EXPECT_EQ(c.bank.emitter[1].frequency_word, nco::FrequencyWord(70000.5, 1e6));
  EXPECT_EQ(c.bank.clip_low, -2048);
  EXPECT_EQ(c.bank.clip_high, 2047);
  EXPECT_EQ(c.half_length_x_nm, 4500000);
  EXPECT_EQ(c.half_length_y_nm, 5000000);
  EXPECT_EQ(c.estimator, impact::Estimator::kMagnitude);
  EXPECT_EQ(c.min_snr_cb, 1250);
}

TEST(ReceiverConfig, UnknownKeysAreNamed) {
  EXPECT_NE(ErrorOf(std::string(kGood) + "colour = 3\n").find("unknown key 'emitter.colour'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "[adc]", "windw = 3\n[adc]")).find("unknown key 'windw' (line"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "length_y_mm", "length_z_mm")).find("unknown key 'psd.length_z_mm'"),
            std::string::npos);
}

TEST(ReceiverConfig, MissingKeysAreNamed) {
  EXPECT_NE(ErrorOf(Replace(kGood, "window_samples = 10000", "")).find("missing key 'window_samples'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "method = \"goertzel\"", "")).find("missing key 'method'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "length_x_mm = 9.0", "")).find("missing key 'psd.length_x_mm'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "frequency_hz = 50000", "")).find("missing key 'emitter.frequency_hz'"), std::string::npos);
  EXPECT_NE(ErrorOf("window_samples = 100\nmethod = \"iq\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n")
                .find("missing key 'emitter'"), std::string::npos);
}

TEST(ReceiverConfig, BadValues) {
  EXPECT_NE(ErrorOf(Replace(kGood, "\"goertzel\"", "\"wavelet\"")).find("method 'wavelet'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "window_samples = 10000", "window_samples = \"many\"")).find("'window_samples' must be an integer"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "window_samples = 10000", "window_samples = 5")).find("outside 10.."), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "id = 7", "id = 1")).find("emitter id 1 appears twice"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "bits = 12", "bits = 24")).find("adc.bits"), std::string::npos);
  EXPECT_NE(ErrorOf("x = [").find("rx.toml: TOML error at line 1"), std::string::npos);
}

TEST(ReceiverConfig, CaptureDependentErrors) {
  EXPECT_NE(ErrorOf(kGood, 2e6).find("sample_rate_hz = 1000000 does not match the capture's 2000000 Hz"),
            std::string::npos);
  const std::string no_rate = Replace(kGood, "sample_rate_hz = 1000000", "");
  EXPECT_EQ(ErrorOf(no_rate, 2e6), "");
  EXPECT_NE(ErrorOf(no_rate, 1.4e5).find("emitter 7: 70000.5 Hz is at or above fs/2 = 70000 Hz"), std::string::npos);
  EXPECT_NE(ErrorOf(no_rate, 1e5).find("emitter 1: 50000 Hz is at or above fs/2"), std::string::npos);
  // 2 fs / N = 200 Hz at N = 10000
  EXPECT_NE(ErrorOf(Replace(kGood, "70000.5", "50150")).find("emitters 1 and 7 are 150 Hz apart, closer than 2*fs/N = 200 Hz"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(kGood, "70000.5", "50200")), "");
}

}  // namespace
}  // namespace vlp::config
