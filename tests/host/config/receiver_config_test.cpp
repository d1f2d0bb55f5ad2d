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
  EXPECT_EQ(f.emitters[1].frequency_hz, 70000.5);
  EXPECT_EQ(f.length_y_mm, 10.0);
  EXPECT_EQ(f.params.emitter[1].frequency_mhz, 70000500u);
  const ReceiverConfig c = BuildReceiverConfig(f, 1e6);
  EXPECT_EQ(c.bank.window_samples, 10000u);
  EXPECT_EQ(c.bank.num_emitters, 2);
  EXPECT_EQ(c.bank.emitter[1].frequency_word, nco::FrequencyWord(70000.5, 1e6));
  EXPECT_EQ(c.bank.clip_low, -2048);
  EXPECT_EQ(c.bank.clip_high, 2047);
  EXPECT_EQ(c.bank.taper_permille, 100);
  EXPECT_EQ(c.half_length_x_nm, 4500000);
  EXPECT_EQ(c.half_length_y_nm, 5000000);
  EXPECT_EQ(c.estimator, impact::Estimator::kMagnitude);
  EXPECT_EQ(c.min_snr_cb, 1250);
}

TEST(ReceiverConfig, UnknownKeysAreNamedWithTheirLine) {
  EXPECT_EQ(ErrorOf(std::string(kGood) + "colour = 3\n"), "rx.toml:18: [emitter #2] colour: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kGood, "[adc]", "windw = 3\n[adc]")), "rx.toml:7: windw: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kGood, "length_y_mm = 10", "length_y_mm = 10\nlength_z_mm = 1")),
            "rx.toml:12: [psd] length_z_mm: unknown key");
  // simulate used to write these for Kasami scenarios: now only with method "cdma".
  EXPECT_EQ(ErrorOf(Replace(kGood, "id = 7", "id = 7\nkasami_index = 1")),
            "rx.toml:17: [emitter #2] kasami_index: goes only with method = \"cdma\"");
}

TEST(ReceiverConfig, MissingKeysAreNamed) {
  EXPECT_EQ(ErrorOf(Replace(kGood, "window_samples = 10000", "")), "rx.toml:1: window_samples: missing");
  EXPECT_EQ(ErrorOf(Replace(kGood, "method = \"goertzel\"", "")), "rx.toml:1: method: missing");
  EXPECT_EQ(ErrorOf(Replace(kGood, "length_x_mm = 9.0", "")), "rx.toml:9: [psd] length_x_mm: missing");
  EXPECT_EQ(ErrorOf(Replace(kGood, "frequency_hz = 50000", "")), "rx.toml:12: [emitter #1] frequency_hz: missing");
  EXPECT_NE(ErrorOf("window_samples = 100\nmethod = \"iq\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n")
                .find("emitter: no [[emitter]] entries"), std::string::npos);
}

TEST(ReceiverConfig, BadValues) {
  EXPECT_EQ(ErrorOf(Replace(kGood, "\"goertzel\"", "\"wavelet\"")),
            "rx.toml:4: method: 'wavelet' is not one of iq, goertzel, fft, bpf, cdma");
  EXPECT_EQ(ErrorOf(Replace(kGood, "window_samples = 10000", "window_samples = \"many\"")),
            "rx.toml:3: window_samples: must be an integer");
  EXPECT_EQ(ErrorOf(Replace(kGood, "window_samples = 10000", "window_samples = 5")),
            "rx.toml:3: window_samples: 5 must be in 10..1048576");
  EXPECT_EQ(ErrorOf(Replace(kGood, "id = 7", "id = 1")), "rx.toml:16: [emitter #2] id: emitter id 1 appears twice");
  EXPECT_EQ(ErrorOf(Replace(kGood, "bits = 12", "bits = 24")), "rx.toml:8: [adc] bits: 24 must be in 2..16");
  EXPECT_NE(ErrorOf("x = [").find("rx.toml"), std::string::npos);
  // Exactness: the rate in whole Hz, frequencies in whole mHz.
  EXPECT_EQ(ErrorOf(Replace(kGood, "sample_rate_hz = 1000000", "sample_rate_hz = 1000000.5")),
            "rx.toml:2: sample_rate_hz: 1000000.5 is not a whole number of Hz");
  EXPECT_EQ(ErrorOf(Replace(kGood, "70000.5", "70000.0005")),
            "rx.toml:17: [emitter #2] frequency_hz: 70000.0005 is not a whole number of mHz (3 decimals at most)");
  EXPECT_EQ(ErrorOf(Replace(kGood, "min_snr_db = 12.5", "min_snr_db = 300")), "rx.toml:6: min_snr_db: 300 must be in -99.99..200");
}

TEST(ReceiverConfig, OldFilesStayValid) {
  // A rate given as a float, no taper, no estimator (defaults), integer lengths.
  EXPECT_EQ(ErrorOf("sample_rate_hz = 1e6\nwindow_samples = 1000\nmethod = \"iq\"\n[psd]\nlength_x_mm = 9\n"
                    "length_y_mm = 9\n[[emitter]]\nid = 1\nfrequency_hz = 50000.0\n"),
            "");
}

TEST(ReceiverConfig, CdmaIsReadWithItsParameters) {
  const std::string cdma =
      "window_samples = 1023\nmethod = \"cdma\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n[cdma]\nkasami_bits = 10\n"
      "[[emitter]]\nid = 1\nfrequency_hz = 100000\nkasami_index = 1\n[[emitter]]\nid = 2\nfrequency_hz = 100000\n"
      "kasami_index = 2\n";
  const ReceiverToml t = ParseReceiverToml(cdma, "rx.toml");
  EXPECT_EQ(t.params.method, Method::kCdma);
  EXPECT_EQ(t.params.kasami_bits, 10);
  EXPECT_EQ(t.params.emitter[1].kasami_index, 2);
  EXPECT_NO_THROW(CheckParams(t.params, "rx.toml"));  // same chip rate: told apart by the codes
  EXPECT_EQ(ErrorOf(Replace(cdma, "kasami_bits = 10", "kasami_bits = 9")),
            "rx.toml:7: [cdma] kasami_bits: 9 is odd (small Kasami sets need an even number of bits)");
  EXPECT_EQ(ErrorOf(Replace(cdma, "kasami_index = 2", "kasami_index = 32")),
            "rx.toml: kasami_index beyond the small set (2^(kasami_bits/2) codes)");
  EXPECT_EQ(ErrorOf(Replace(cdma, "[cdma]\nkasami_bits = 10\n", "")),
            "rx.toml:1: method \"cdma\" needs a [cdma] table with kasami_bits");
  EXPECT_EQ(ErrorOf(std::string(kGood) + "[cdma]\nkasami_bits = 10\n"),
            "rx.toml:18: cdma: [cdma] goes only with method = \"cdma\"");
}

TEST(ReceiverConfig, CaptureDependentErrors) {
  EXPECT_EQ(ErrorOf(kGood, 2e6), "rx.toml: sample_rate_hz = 1000000 does not match the capture's 2000000 Hz");
  const std::string no_rate = Replace(kGood, "sample_rate_hz = 1000000", "");
  EXPECT_EQ(ErrorOf(no_rate, 2e6), "");
  EXPECT_EQ(ErrorOf(no_rate, 1.4e5), "rx.toml: emitter 7: 70000.5 Hz is at or above fs/2 = 70000 Hz");
  EXPECT_EQ(ErrorOf(no_rate, 1e5), "rx.toml: emitter 1: 50000 Hz is at or above fs/2 = 50000 Hz");
  EXPECT_EQ(ErrorOf(no_rate, 1e6 + 0.5),
            "rx.toml: the capture's sample rate 1000000.5 Hz is not a whole number of Hz (receiver.toml's unit)");
  // 2 fs / N = 200 Hz at N = 10000
  EXPECT_EQ(ErrorOf(Replace(kGood, "70000.5", "50150")),
            "rx.toml: emitters 1 and 7 are 150 Hz apart, closer than 2*fs/N = 200 Hz");
  EXPECT_EQ(ErrorOf(Replace(kGood, "70000.5", "50200")), "");
}

}  // namespace
}  // namespace vlp::config
