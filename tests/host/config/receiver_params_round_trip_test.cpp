// words -> params -> receiver.toml -> params -> words is the identity over a
// seeded random set of valid params (every method, threshold and unit).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "vlp/common/error.h"
#include "vlp/config/config_words.h"
#include "vlp/config/receiver_toml.h"

namespace vlp::config {
namespace {

bool SameParams(const ReceiverParams& a, const ReceiverParams& b) {
  bool same = a.sample_rate_hz == b.sample_rate_hz && a.window_samples == b.window_samples && a.method == b.method &&
              a.taper_permille == b.taper_permille && a.estimator == b.estimator && a.min_snr_cb == b.min_snr_cb &&
              a.min_amplitude_q8 == b.min_amplitude_q8 &&
              a.detection_pfa_fe15 == b.detection_pfa_fe15 && a.interference_test == b.interference_test &&
              a.adc_bits == b.adc_bits && a.psd_x_nm == b.psd_x_nm &&
              a.psd_y_nm == b.psd_y_nm && a.kasami_bits == b.kasami_bits && a.num_emitters == b.num_emitters;
  for (size_t k = 0; same && k < a.num_emitters; ++k)
    same = a.emitter[k].id == b.emitter[k].id && a.emitter[k].frequency_mhz == b.emitter[k].frequency_mhz &&
           a.emitter[k].kasami_index == b.emitter[k].kasami_index;
  return same;
}

// A random ReceiverParams that Validate() accepts.
ReceiverParams RandomValid(std::mt19937_64& rng) {
  const auto pick = [&](uint64_t lo, uint64_t hi) { return std::uniform_int_distribution<uint64_t>(lo, hi)(rng); };
  for (;;) {
    ReceiverParams p;
    p.method = static_cast<Method>(pick(0, kMethodCount - 1));
    p.sample_rate_hz = static_cast<uint32_t>(pick(0, 3) == 0 ? pick(1000, 4294967295u) : pick(1000, 10000000));
    p.window_samples = static_cast<uint32_t>(pick(0, 1) ? pick(demod::kMinWindowSamples, 20000)
                                                        : pick(demod::kMinWindowSamples, demod::kMaxWindowSamples));
    p.taper_permille = static_cast<uint16_t>(pick(0, 1000));
    p.estimator = pick(0, 1) ? impact::Estimator::kMagnitude : impact::Estimator::kCoherent;
    if (pick(0, 1)) p.min_snr_cb = static_cast<int16_t>(static_cast<int64_t>(pick(0, 29999)) - 9999);
    if (pick(0, 1)) p.min_amplitude_q8 = static_cast<uint32_t>(pick(0, 2) ? pick(1, 1u << 20) : pick(1, 0xFFFFFFFFu));
    if (pick(0, 1)) p.detection_pfa_fe15 = pick(0, 1) ? pick(1, impact::kPfaUnitsPerOne) : pick(1, 1000);
    p.interference_test = pick(0, 1);
    p.adc_bits = static_cast<uint8_t>(pick(2, 16));
    p.psd_x_nm = static_cast<uint32_t>(pick(1, kMaxPsdLengthNm));
    p.psd_y_nm = static_cast<uint32_t>(pick(0, 1) ? p.psd_x_nm : pick(1, kMaxPsdLengthNm));
    if (p.method == Method::kCdma) p.kasami_bits = static_cast<uint8_t>(2 * pick(2, 6));
    p.num_emitters = static_cast<uint8_t>(pick(1, demod::kMaxEmitters));
    const uint64_t max_mhz = std::min<uint64_t>(uint64_t{p.sample_rate_hz} * 500 - 1, kMaxFrequencyMhz);
    const uint64_t codes = p.method == Method::kCdma ? uint64_t{1} << (p.kasami_bits / 2) : 1;
    const uint64_t chip_mhz = pick(1, max_mhz);
    for (size_t k = 0; k < p.num_emitters; ++k) {
      p.emitter[k].id = static_cast<uint16_t>(pick(0, 65535));
      p.emitter[k].frequency_mhz = static_cast<uint32_t>(p.method == Method::kCdma && pick(0, 1) ? chip_mhz : pick(1, max_mhz));
      if (p.method == Method::kCdma) p.emitter[k].kasami_index = static_cast<uint16_t>(pick(0, codes - 1));
    }
    if (Validate(p) == ParamsStatus::kOk) return p;
  }
}

TEST(ReceiverParamsRoundTrip, WordsTomlWordsIsTheIdentity) {
  std::mt19937_64 rng(20261217);
  size_t per_method[kMethodCount] = {};
  for (int i = 0; i < 3000; ++i) {
    const ReceiverParams p = RandomValid(rng);
    ++per_method[static_cast<size_t>(p.method)];
    const std::string words = ReceiverWordsText(p);
    const ReceiverParams from_words = ParseReceiverWordsText(words, "words");
    ASSERT_TRUE(SameParams(p, from_words)) << words;
    const std::string toml = ReceiverTomlText(from_words);
    const ReceiverToml read = ParseReceiverToml(toml, "rx.toml");
    ASSERT_TRUE(read.sample_rate_given);
    ASSERT_TRUE(SameParams(p, read.params)) << words << "\n" << toml;
    ASSERT_EQ(ReceiverWordsText(read.params), words) << toml;
    ASSERT_NO_THROW(CheckParams(read.params, "rx.toml")) << toml;
  }
  for (size_t m = 0; m < kMethodCount; ++m) EXPECT_GT(per_method[m], 300u) << MethodName(static_cast<Method>(m));
}

TEST(ConfigWords, RoundingAndExactness) {
  const auto q8 = [](const char* w) { return ParseReceiverWordsText(w, "w").min_amplitude_q8; };
  EXPECT_EQ(q8("min_amplitude_lsb=0.001"), 0u);       // 0.256 / 256 -> 0
  EXPECT_EQ(q8("min_amplitude_lsb=0.002"), 1u);       // 0.512 -> 1
  EXPECT_EQ(q8("min_amplitude_lsb=0.00390625"), 1u);  // exactly 1/256
  EXPECT_EQ(q8("min_amplitude_lsb=16777215.99609375"), 0xFFFFFFFFu);
  EXPECT_THROW(q8("min_amplitude_lsb=16777216"), Error);
  EXPECT_EQ(ParseReceiverWordsText("min_snr_db=-99.99", "w").min_snr_cb, -9999);
  EXPECT_THROW(ParseReceiverWordsText("min_snr_db=-100", "w"), Error);
  EXPECT_THROW(ParseReceiverWordsText("min_snr_db=1.005", "w"), Error);  // 2 decimals: exact centi-dB
  const auto pfa = [](const char* w) { return ParseReceiverWordsText(w, "w").detection_pfa_fe15; };
  EXPECT_EQ(pfa("fs=1000"), impact::kDefaultPfaUnits);
  EXPECT_EQ(pfa("detection_pfa=0.000000000000001"), 1u);
  EXPECT_EQ(pfa("detection_pfa=1"), impact::kPfaUnitsPerOne);
  EXPECT_THROW(pfa("detection_pfa=0"), Error);
  EXPECT_THROW(pfa("detection_pfa=1.000000000000001"), Error);
  EXPECT_THROW(pfa("detection_pfa=0.0000000000000001"), Error);  // 16 places
  EXPECT_THROW(pfa("detection_pfa=1e-6"), Error);                // no exponent in words
  EXPECT_EQ(ParseReceiverToml("window_samples = 1000\nmethod = \"iq\"\ndetection_pfa = 1e-4\n[psd]\nlength_x_mm = 9\n"
                              "length_y_mm = 9\n[[emitter]]\nid = 1\nfrequency_hz = 1000\n", "t")
                .params.detection_pfa_fe15,
            100000000000u);
  EXPECT_THROW(ParseReceiverWordsText("emitter=1:5.0001", "w"), Error);
  EXPECT_EQ(ParseReceiverWordsText("emitter=1:1000:3", "w").emitter[0].kasami_index, 3);
  try {
    ParseReceiverWordsText("fs=1000 colour=red", "w");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "w: unknown config word 'colour'");
  }
}

TEST(ConfigWords, WriterPrintsTheExactDecimal) {
  ReceiverParams p;
  p.min_amplitude_q8 = 1;
  p.min_snr_cb = -5;
  p.detection_pfa_fe15 = 7;
  p.psd_x_nm = 1;
  p.taper_permille = 0;
  p.emitter[p.num_emitters++] = {3, 1, 0};
  EXPECT_EQ(ReceiverWordsText(p),
            "method=iq fs=1000000 window=10000 taper=0 estimator=coherent min_snr_db=-0.05 "
            "min_amplitude_lsb=0.00390625 detection_pfa=0.000000000000007 psd_x_mm=0.000001 psd_y_mm=9 emitter=3:0.001");
  char small[16];
  EXPECT_EQ(WriteReceiverWords(p, small, sizeof small), 0u);  // too small: refused, not cut
}

}  // namespace
}  // namespace vlp::config
