// config::Validate: each status from one change to valid params, and the
// bank's checks reached through ToReceiverConfig (not repeated).
#include "vlp/config/receiver_params.h"

#include <gtest/gtest.h>

#include <functional>
#include <utility>
#include <vector>

namespace vlp::config {
namespace {

constexpr ReceiverParams Valid() {
  ReceiverParams p;
  p.num_emitters = 2;
  p.emitter[0] = {1, 50000000, 0};
  p.emitter[1] = {2, 70000000, 0};
  return p;
}
static_assert(Validate(Valid()) == ParamsStatus::kOk, "Validate runs at compile time too");

TEST(ReceiverParams, EveryStatusFromOneChange) {
  const std::vector<std::pair<ParamsStatus, std::function<void(ReceiverParams&)>>> cases = {
      {ParamsStatus::kSampleRateZero, [](ReceiverParams& p) { p.sample_rate_hz = 0; }},
      {ParamsStatus::kMethodUnknown, [](ReceiverParams& p) { p.method = static_cast<Method>(9); }},
      {ParamsStatus::kEstimatorUnknown, [](ReceiverParams& p) { p.estimator = static_cast<impact::Estimator>(7); }},
      {ParamsStatus::kAdcBits, [](ReceiverParams& p) { p.adc_bits = 1; }},
      {ParamsStatus::kPsdLength, [](ReceiverParams& p) { p.psd_y_nm = 0; }},
      {ParamsStatus::kPsdLength, [](ReceiverParams& p) { p.psd_x_nm = kMaxPsdLengthNm + 1; }},
      {ParamsStatus::kSnrThreshold, [](ReceiverParams& p) { p.min_snr_cb = -10000; }},
      {ParamsStatus::kDetectionPfa, [](ReceiverParams& p) { p.detection_pfa_fe15 = 0; }},
      {ParamsStatus::kDetectionPfa, [](ReceiverParams& p) { p.detection_pfa_fe15 = impact::kPfaUnitsPerOne + 1; }},
      {ParamsStatus::kDuplicateId, [](ReceiverParams& p) { p.emitter[1].id = 1; }},
      {ParamsStatus::kKasamiWithoutCdma, [](ReceiverParams& p) { p.kasami_bits = 10; }},
      {ParamsStatus::kKasamiWithoutCdma, [](ReceiverParams& p) { p.emitter[0].kasami_index = 1; }},
      {ParamsStatus::kKasamiBits, [](ReceiverParams& p) { p.method = Method::kCdma; p.kasami_bits = 7; }},
      {ParamsStatus::kKasamiIndex, [](ReceiverParams& p) {
         p.method = Method::kCdma;
         p.kasami_bits = 4;
         p.emitter[1].kasami_index = 4;
       }},
      {ParamsStatus::kKasamiIndexTwice, [](ReceiverParams& p) { p.method = Method::kCdma; p.kasami_bits = 4; }},
      {ParamsStatus::kNoEmitters, [](ReceiverParams& p) { p.num_emitters = 0; }},
      {ParamsStatus::kTooManyEmitters, [](ReceiverParams& p) { p.num_emitters = 9; }},
      {ParamsStatus::kWindowTooShort, [](ReceiverParams& p) { p.window_samples = 9; }},
      {ParamsStatus::kWindowTooLong, [](ReceiverParams& p) { p.window_samples = demod::kMaxWindowSamples + 1; }},
      {ParamsStatus::kFrequencyAboveNyquist, [](ReceiverParams& p) { p.emitter[1].frequency_mhz = 500000000; }},
      {ParamsStatus::kFrequencyZero, [](ReceiverParams& p) { p.emitter[0].frequency_mhz = 0; }},
      {ParamsStatus::kEmittersTooClose, [](ReceiverParams& p) { p.emitter[1].frequency_mhz = 50199000; }},
      {ParamsStatus::kTaperTooLong, [](ReceiverParams& p) { p.taper_permille = 1001; }},
  };
  for (const auto& [want, change] : cases) {
    ReceiverParams p = Valid();
    change(p);
    EXPECT_EQ(Validate(p), want) << ParamsStatusText(want);
  }
  // 2 fs / N = 200 Hz at N = 10000: 200 Hz apart is enough; CDMA emitters may share a chip rate.
  ReceiverParams p = Valid();
  p.emitter[1].frequency_mhz = 50200000;
  EXPECT_EQ(Validate(p), ParamsStatus::kOk);
  p.method = Method::kCdma;
  p.kasami_bits = 4;
  p.emitter[1] = {2, 50000000, 3};
  EXPECT_EQ(Validate(p), ParamsStatus::kOk);
}

TEST(ReceiverParams, ToReceiverConfigAppliesEverySetting) {
  ReceiverParams p = Valid();
  p.psd_x_nm = 9000001;  // odd: the half rounds up
  p.adc_bits = 12;
  p.estimator = impact::Estimator::kMagnitude;
  p.min_snr_cb = 1250;
  p.min_amplitude_q8 = 640;
  p.taper_permille = 250;
  const ReceiverConfig r = ToReceiverConfig(p);
  EXPECT_EQ(r.half_length_x_nm, 4500001);
  EXPECT_EQ(r.half_length_y_nm, 4500000);
  EXPECT_EQ(r.bank.clip_low, -2048);
  EXPECT_EQ(r.bank.clip_high, 2047);
  EXPECT_EQ(r.bank.taper_permille, 250);
  EXPECT_EQ(r.bank.emitter[1].frequency_word, nco::FrequencyWord(70000.0, 1e6));
  EXPECT_EQ(r.estimator, impact::Estimator::kMagnitude);
  EXPECT_EQ(r.min_snr_cb, 1250);
  EXPECT_EQ(r.min_amplitude_q8, 640u);
  // -2 ln 1e-6 = 27.631 in Q16 by default; P_fa = 1e-4: 18.421; 1: off.
  EXPECT_EQ(r.detection_multiple_q16, 1810827u);
  EXPECT_EQ(ReceiverConfig{}.detection_multiple_q16, r.detection_multiple_q16);  // one default
  p.detection_pfa_fe15 = 100000000000;
  EXPECT_EQ(ToReceiverConfig(p).detection_multiple_q16, 1207218u);
  p.detection_pfa_fe15 = impact::kPfaUnitsPerOne;
  EXPECT_EQ(ToReceiverConfig(p).detection_multiple_q16, 0u);
  p.adc_bits = 16;
  EXPECT_EQ(ToReceiverConfig(p).bank.clip_low, -32768);
}

}  // namespace
}  // namespace vlp::config
