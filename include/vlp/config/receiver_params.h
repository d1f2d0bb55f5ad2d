// The receiver's settings, one integer-only schema for the firmware and the
// host (docs/receiver-toml.md): the firmware's key=value config words and
// receiver.toml both read into ReceiverParams and are written from it, and
// ToReceiverConfig() is the one place the core's ReceiverConfig is made
// (frequency words, half lengths, rails, estimator, thresholds), so the
// firmware and `vlp replay` apply every setting the same way.
//
// Units: Hz (sample rate), mHz (emitter frequencies: the config frame's
// unit), nm (PSD lengths), permille (taper), centi-dB (SNR threshold),
// 1/256 LSB (amplitude threshold: the measurement's Q8), 1e-15 (the
// detection's false-alarm probability).
//
// Freestanding (no heap, no exceptions, no libc beyond stddef/stdint).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/impact/detection.h"
#include "vlp/impact/impact_point.h"
#include "vlp/nco/nco.h"
#include "vlp/receiver/receiver.h"

namespace vlp::config {

// Every method the toolkit knows; the firmware runs kIq and kGoertzel.
enum class Method : uint8_t { kIq, kGoertzel, kFft, kBpf, kCdma };
inline constexpr size_t kMethodCount = 5;

constexpr const char* MethodName(Method m) {
  switch (m) {
    case Method::kIq: return "iq";
    case Method::kGoertzel: return "goertzel";
    case Method::kFft: return "fft";
    case Method::kBpf: return "bpf";
    case Method::kCdma: return "cdma";
  }
  return "?";
}

constexpr const char* EstimatorName(impact::Estimator e) {
  return e == impact::Estimator::kMagnitude ? "magnitude" : "coherent";
}

// "Off" thresholds (a measurement never falls below them).
inline constexpr int16_t kSnrThresholdOffCb = -9999;
inline constexpr int16_t kMaxSnrThresholdCb = 20000;
inline constexpr uint32_t kMaxPsdLengthNm = 1000000000;  // 1 m
inline constexpr uint32_t kMaxFrequencyMhz = 0xFFFFFFFFu;
// Kasami small sets exist for an even number of bits 4..12 (host/cdma).
inline constexpr uint8_t kMinKasamiBits = 4;
inline constexpr uint8_t kMaxKasamiBits = 12;

struct EmitterParams {
  uint16_t id = 0;
  uint32_t frequency_mhz = 0;  // FDMA carrier; CDMA chip rate
  uint16_t kasami_index = 0;   // cdma only: the code's index in the small set
};

struct ReceiverParams {
  uint32_t sample_rate_hz = 1000000;
  uint32_t window_samples = 10000;
  Method method = Method::kIq;
  uint16_t taper_permille = 100;  // iq and goertzel; fft and bpf stay rectangular
  impact::Estimator estimator = impact::Estimator::kCoherent;
  int16_t min_snr_cb = kSnrThresholdOffCb;  // below: kFlagLowSignal
  uint32_t min_amplitude_q8 = 0;            // below: kFlagLowSignal
  uint64_t detection_pfa_fe15 = impact::kDefaultPfaUnits;  // P_fa in 1e-15; 1e15 = 1: off
  bool interference_test = true;            // iq and goertzel: kFlagInterference (impact/interference.h)
  uint8_t adc_bits = 16;                    // rails -2^(bits-1) .. 2^(bits-1)-1
  uint32_t psd_x_nm = 9000000;
  uint32_t psd_y_nm = 9000000;
  uint8_t kasami_bits = 0;  // cdma only (even, 4..12)
  uint8_t num_emitters = 0;
  EmitterParams emitter[demod::kMaxEmitters] = {};
};

// The frequency as the double nearest its decimal text: what a correctly
// rounded parser gives for frequency_hz (mHz and 1000 are exact doubles).
constexpr double FrequencyHz(const EmitterParams& e) { return static_cast<double>(e.frequency_mhz) / 1000.0; }

// The core's configuration (the firmware's and replay's for iq/goertzel;
// fft/bpf use its rails and thresholds).
constexpr ReceiverConfig ToReceiverConfig(const ReceiverParams& p) {
  ReceiverConfig r;
  r.bank.window_samples = p.window_samples;
  r.bank.taper_permille = p.taper_permille;
  r.bank.num_emitters = p.num_emitters;
  const size_t n = p.num_emitters <= demod::kMaxEmitters ? p.num_emitters : demod::kMaxEmitters;
  for (size_t k = 0; k < n; ++k) {
    r.bank.emitter[k].id = p.emitter[k].id;
    r.bank.emitter[k].frequency_word =
        nco::FrequencyWord(FrequencyHz(p.emitter[k]), static_cast<double>(p.sample_rate_hz));
  }
  // round(L / 2), halves away from zero.
  r.half_length_x_nm = static_cast<int32_t>((p.psd_x_nm + 1) / 2);
  r.half_length_y_nm = static_cast<int32_t>((p.psd_y_nm + 1) / 2);
  if (p.adc_bits >= 2 && p.adc_bits < 16) {
    r.bank.clip_low = static_cast<int16_t>(-(1 << (p.adc_bits - 1)));
    r.bank.clip_high = static_cast<int16_t>((1 << (p.adc_bits - 1)) - 1);
  }
  r.estimator = p.estimator;
  r.min_amplitude_q8 = p.min_amplitude_q8;
  r.min_snr_cb = p.min_snr_cb;
  r.detection_multiple_q16 = impact::NoiseMultipleQ16(p.detection_pfa_fe15);
  r.interference_test = p.interference_test;
  return r;
}

enum class ParamsStatus : uint8_t {
  kOk = 0,
  kSampleRateZero,
  kMethodUnknown,
  kEstimatorUnknown,
  kAdcBits,
  kPsdLength,
  kSnrThreshold,
  kDetectionPfa,
  kDuplicateId,
  kKasamiBits,
  kKasamiIndex,
  kKasamiIndexTwice,
  kKasamiWithoutCdma,
  // The bank's own checks (demod::Validate), one each:
  kNoEmitters,
  kTooManyEmitters,
  kWindowTooShort,
  kWindowTooLong,
  kFrequencyAboveNyquist,
  kFrequencyZero,
  kEmittersTooClose,
  kTaperTooLong,
  kRailsInverted,
};

constexpr const char* ParamsStatusText(ParamsStatus s) {
  switch (s) {
    case ParamsStatus::kOk: return demod::ConfigStatusText(demod::ConfigStatus::kOk);
    case ParamsStatus::kSampleRateZero: return "sample rate is zero";
    case ParamsStatus::kMethodUnknown: return "method is not one of iq, goertzel, fft, bpf, cdma";
    case ParamsStatus::kEstimatorUnknown: return "impact estimator is not coherent or magnitude";
    case ParamsStatus::kAdcBits: return "adc bits outside 2..16";
    case ParamsStatus::kPsdLength: return "PSD length outside (0, 1000] mm";
    case ParamsStatus::kSnrThreshold: return "min SNR outside -99.99..200 dB";
    case ParamsStatus::kDetectionPfa: return "detection_pfa outside 1e-15..1";
    case ParamsStatus::kDuplicateId: return "two emitters have the same id";
    case ParamsStatus::kKasamiBits: return "kasami_bits is not an even number in 4..12";
    case ParamsStatus::kKasamiIndex: return "kasami_index beyond the small set (2^(kasami_bits/2) codes)";
    case ParamsStatus::kKasamiIndexTwice: return "two emitters have the same kasami_index";
    case ParamsStatus::kKasamiWithoutCdma: return "kasami parameters given for a method other than cdma";
    case ParamsStatus::kNoEmitters: return demod::ConfigStatusText(demod::ConfigStatus::kNoEmitters);
    case ParamsStatus::kTooManyEmitters: return demod::ConfigStatusText(demod::ConfigStatus::kTooManyEmitters);
    case ParamsStatus::kWindowTooShort: return demod::ConfigStatusText(demod::ConfigStatus::kWindowTooShort);
    case ParamsStatus::kWindowTooLong: return demod::ConfigStatusText(demod::ConfigStatus::kWindowTooLong);
    case ParamsStatus::kFrequencyAboveNyquist:
      return demod::ConfigStatusText(demod::ConfigStatus::kFrequencyAboveNyquist);
    case ParamsStatus::kFrequencyZero: return demod::ConfigStatusText(demod::ConfigStatus::kFrequencyZero);
    case ParamsStatus::kEmittersTooClose: return demod::ConfigStatusText(demod::ConfigStatus::kEmittersTooClose);
    case ParamsStatus::kTaperTooLong: return demod::ConfigStatusText(demod::ConfigStatus::kTaperTooLong);
    case ParamsStatus::kRailsInverted: return demod::ConfigStatusText(demod::ConfigStatus::kRailsInverted);
  }
  return "unknown";
}

constexpr ParamsStatus FromBankStatus(demod::ConfigStatus s) {
  switch (s) {
    case demod::ConfigStatus::kOk: return ParamsStatus::kOk;
    case demod::ConfigStatus::kNoEmitters: return ParamsStatus::kNoEmitters;
    case demod::ConfigStatus::kTooManyEmitters: return ParamsStatus::kTooManyEmitters;
    case demod::ConfigStatus::kWindowTooShort: return ParamsStatus::kWindowTooShort;
    case demod::ConfigStatus::kWindowTooLong: return ParamsStatus::kWindowTooLong;
    case demod::ConfigStatus::kFrequencyAboveNyquist: return ParamsStatus::kFrequencyAboveNyquist;
    case demod::ConfigStatus::kFrequencyZero: return ParamsStatus::kFrequencyZero;
    case demod::ConfigStatus::kEmittersTooClose: return ParamsStatus::kEmittersTooClose;
    case demod::ConfigStatus::kTaperTooLong: return ParamsStatus::kTaperTooLong;
    case demod::ConfigStatus::kRailsInverted: return ParamsStatus::kRailsInverted;
  }
  return ParamsStatus::kMethodUnknown;
}

constexpr bool KasamiBitsValid(uint8_t bits) {
  return bits >= kMinKasamiBits && bits <= kMaxKasamiBits && bits % 2 == 0;
}

// Every check, in order; the first failing one. The bank's checks
// (demod::Validate) run on ToReceiverConfig(p); CDMA emitters share one chip
// rate and are told apart by their codes, so the bank's spacing does not
// apply to them.
constexpr ParamsStatus Validate(const ReceiverParams& p) {
  if (p.sample_rate_hz == 0) return ParamsStatus::kSampleRateZero;
  if (static_cast<uint8_t>(p.method) >= kMethodCount) return ParamsStatus::kMethodUnknown;
  if (p.estimator != impact::Estimator::kCoherent && p.estimator != impact::Estimator::kMagnitude)
    return ParamsStatus::kEstimatorUnknown;
  if (p.adc_bits < 2 || p.adc_bits > 16) return ParamsStatus::kAdcBits;
  if (p.psd_x_nm == 0 || p.psd_x_nm > kMaxPsdLengthNm || p.psd_y_nm == 0 || p.psd_y_nm > kMaxPsdLengthNm)
    return ParamsStatus::kPsdLength;
  if (p.min_snr_cb < kSnrThresholdOffCb || p.min_snr_cb > kMaxSnrThresholdCb) return ParamsStatus::kSnrThreshold;
  if (p.detection_pfa_fe15 == 0 || p.detection_pfa_fe15 > impact::kPfaUnitsPerOne) return ParamsStatus::kDetectionPfa;
  const demod::ConfigStatus bank = demod::Validate(ToReceiverConfig(p).bank);
  if (bank != demod::ConfigStatus::kOk &&
      !(p.method == Method::kCdma && bank == demod::ConfigStatus::kEmittersTooClose))
    return FromBankStatus(bank);
  for (size_t k = 0; k < p.num_emitters; ++k)
    for (size_t j = 0; j < k; ++j)
      if (p.emitter[j].id == p.emitter[k].id) return ParamsStatus::kDuplicateId;
  if (p.method != Method::kCdma) {
    if (p.kasami_bits != 0) return ParamsStatus::kKasamiWithoutCdma;
    for (size_t k = 0; k < p.num_emitters; ++k)
      if (p.emitter[k].kasami_index != 0) return ParamsStatus::kKasamiWithoutCdma;
    return ParamsStatus::kOk;
  }
  if (!KasamiBitsValid(p.kasami_bits)) return ParamsStatus::kKasamiBits;
  const uint32_t codes = uint32_t{1} << (p.kasami_bits / 2);
  for (size_t k = 0; k < p.num_emitters; ++k) {
    if (p.emitter[k].kasami_index >= codes) return ParamsStatus::kKasamiIndex;
    for (size_t j = 0; j < k; ++j)
      if (p.emitter[j].kasami_index == p.emitter[k].kasami_index) return ParamsStatus::kKasamiIndexTwice;
  }
  return ParamsStatus::kOk;
}

}  // namespace vlp::config
