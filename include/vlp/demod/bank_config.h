// Configuration shared by the demodulator banks (IQ and Goertzel).
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::demod {

// Most emitters one receiver discriminates at once (FDMA).
inline constexpr size_t kMaxEmitters = 8;
// Window lengths the banks accept; accumulators are sized for the maximum
// (docs/fixed-point.md).
inline constexpr uint32_t kMinWindowSamples = 10;
inline constexpr uint32_t kMaxWindowSamples = uint32_t{1} << 20;

struct EmitterSpec {
  uint16_t id = 0;
  uint32_t frequency_word = 0;  // nco::FrequencyWord(f, fs)
};

struct BankConfig {
  uint32_t window_samples = 10000;
  uint8_t num_emitters = 0;
  EmitterSpec emitter[kMaxEmitters] = {};
  // A sample at or beyond a rail counts as clipped (a 12-bit ADC centred by
  // its offset register spans -2048..2047).
  int16_t clip_low = -32768;
  int16_t clip_high = 32767;
  // Tukey taper of each window, as the tapered fraction in 1/1000 (both
  // ends together); 0 = rectangular integrate-and-dump (window_taper.h).
  uint16_t taper_permille = 0;
};

enum class ConfigStatus : uint8_t {
  kOk = 0,
  kNoEmitters,
  kTooManyEmitters,
  kWindowTooShort,
  kWindowTooLong,
  kFrequencyAboveNyquist,  // word >= 2^31, i.e. f >= fs/2
  kFrequencyZero,
  kEmittersTooClose,       // closer than 2 fs / N: the window cannot separate them
  kTaperTooLong,           // more than the whole window
  kRailsInverted,          // clip_high <= clip_low
};

constexpr const char* ConfigStatusText(ConfigStatus s) {
  switch (s) {
    case ConfigStatus::kOk: return "ok";
    case ConfigStatus::kNoEmitters: return "no emitters configured";
    case ConfigStatus::kTooManyEmitters: return "more emitters than the bank holds (8)";
    case ConfigStatus::kWindowTooShort: return "window shorter than 10 samples";
    case ConfigStatus::kWindowTooLong: return "window longer than 2^20 samples";
    case ConfigStatus::kFrequencyAboveNyquist: return "emitter frequency at or above fs/2";
    case ConfigStatus::kFrequencyZero: return "emitter frequency is zero";
    case ConfigStatus::kEmittersTooClose: return "two emitters closer than 2*fs/N";
    case ConfigStatus::kTaperTooLong: return "window taper above 1000 permille";
    case ConfigStatus::kRailsInverted: return "clip_high is not above clip_low";
  }
  return "unknown";
}

constexpr ConfigStatus Validate(const BankConfig& c) {
  if (c.num_emitters == 0) return ConfigStatus::kNoEmitters;
  if (c.num_emitters > kMaxEmitters) return ConfigStatus::kTooManyEmitters;
  if (c.window_samples < kMinWindowSamples) return ConfigStatus::kWindowTooShort;
  if (c.window_samples > kMaxWindowSamples) return ConfigStatus::kWindowTooLong;
  if (c.taper_permille > 1000) return ConfigStatus::kTaperTooLong;
  if (c.clip_high <= c.clip_low) return ConfigStatus::kRailsInverted;
  // 2 fs / N as a frequency word: 2 * 2^32 / N.
  const uint64_t min_spacing = (uint64_t{2} << 32) / c.window_samples;
  for (size_t k = 0; k < c.num_emitters; ++k) {
    const uint32_t w = c.emitter[k].frequency_word;
    if (w == 0) return ConfigStatus::kFrequencyZero;
    if (w >= (uint32_t{1} << 31)) return ConfigStatus::kFrequencyAboveNyquist;
    for (size_t j = 0; j < k; ++j) {
      const uint32_t v = c.emitter[j].frequency_word;
      const uint64_t d = w > v ? uint64_t{w} - v : uint64_t{v} - w;
      if (d < min_spacing) return ConfigStatus::kEmittersTooClose;
    }
  }
  return ConfigStatus::kOk;
}

}  // namespace vlp::demod
