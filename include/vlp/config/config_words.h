// The receiver's key=value config words (the firmware's command line, and
// `vlp config --from-words/--to-words`): the one parser and the one writer.
// Format and units: docs/receiver-toml.md ("Config words").
//
//   method=iq|goertzel|fft|bpf|cdma   fs=HZ   window=N   taper=FRACTION
//   estimator=coherent|magnitude   min_snr_db=DB   min_amplitude_lsb=LSB
//   detection_pfa=P   interference=on|off
//   adc_bits=B   psd_mm=MM | psd_x_mm=MM psd_y_mm=MM   kasami_bits=B
//   emitter=ID:FREQ_HZ[:KASAMI_INDEX]   (repeatable, 1..8)
//
// Decimals are exact where the unit is decimal (taper 3, FREQ_HZ 3, mm 6,
// dB 2 places, detection_pfa 15: more is refused); min_amplitude_lsb takes up to 8 decimals and
// is rounded to the nearest 1/256 LSB (the writer prints it exactly).
//
// Freestanding: no heap, no locale, no strtod.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/config/receiver_params.h"

namespace vlp::config {

struct Word {
  const char* key = nullptr;
  size_t key_len = 0;
  const char* value = nullptr;  // nullptr: the word has no '='
  size_t value_len = 0;
};

namespace words_detail {

[[gnu::noinline]] constexpr bool Equal(const char* a, size_t n, const char* b) {
  size_t i = 0;
  for (; i < n; ++i)
    if (b[i] == '\0' || a[i] != b[i]) return false;
  return b[i] == '\0';
}

constexpr bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

constexpr bool ParseUnsigned(const char* s, size_t n, uint32_t& out) {
  if (n == 0) return false;
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    v = v * 10 + static_cast<uint32_t>(s[i] - '0');
    if (v > 0xFFFFFFFFu) return false;
  }
  out = static_cast<uint32_t>(v);
  return true;
}

// "-12.5" -> -1250 at decimals = 2 (units of 10^-decimals); at most
// `decimals` decimals, |value| <= 2^53 units; a sign only if `sign`.
[[gnu::noinline]] constexpr bool ParseDecimal(const char* s, size_t n, int decimals, bool sign, int64_t& out) {
  bool negative = false;
  size_t i = 0;
  if (sign && n > 0 && s[0] == '-') {
    negative = true;
    i = 1;
  }
  uint64_t v = 0;
  int frac = -1;
  size_t digits = 0;
  for (; i < n; ++i) {
    if (s[i] == '.' && frac < 0) {
      frac = 0;
      continue;
    }
    if (s[i] < '0' || s[i] > '9') return false;
    if (frac >= 0 && ++frac > decimals) return false;
    v = v * 10 + static_cast<uint64_t>(s[i] - '0');
    if (v > (uint64_t{1} << 53)) return false;
    ++digits;
  }
  if (digits == 0) return false;
  for (int f = frac < 0 ? 0 : frac; f < decimals; ++f) {
    v *= 10;
    if (v > (uint64_t{1} << 53)) return false;
  }
  out = negative ? -static_cast<int64_t>(v) : static_cast<int64_t>(v);
  return true;
}

// Appends to a fixed buffer; ok() turns false once it would overflow.
class Writer {
 public:
  constexpr Writer(char* buf, size_t cap) : buf_(buf), cap_(cap) {
    if (cap_ > 0) buf_[0] = '\0';
  }
  constexpr Writer& Put(const char* s) {
    for (; *s != '\0'; ++s) PutChar(*s);
    return *this;
  }
  constexpr Writer& PutChar(char c) {
    if (n_ + 1 < cap_) {
      buf_[n_++] = c;
      buf_[n_] = '\0';
    } else {
      ok_ = false;
    }
    return *this;
  }
  constexpr Writer& PutUnsigned(uint64_t v) {
    char digits[20] = {};
    size_t d = 0;
    do {
      digits[d++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (d > 0) PutChar(digits[--d]);
    return *this;
  }
  // v in units of 10^-decimals, trailing zeros dropped ("9", "9.5", "-0.25").
  constexpr Writer& PutDecimal(int64_t v, int decimals) {
    uint64_t u = v < 0 ? static_cast<uint64_t>(-(v + 1)) + 1 : static_cast<uint64_t>(v);
    if (v < 0) PutChar('-');
    uint64_t scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10;
    PutUnsigned(u / scale);
    uint64_t frac = u % scale;
    if (frac == 0) return *this;
    int places = decimals;
    while (frac % 10 == 0) {
      frac /= 10;
      --places;
    }
    PutChar('.');
    uint64_t div = 1;
    for (int i = 1; i < places; ++i) div *= 10;
    for (; div > 0; div /= 10) PutChar(static_cast<char>('0' + (frac / div) % 10));
    return *this;
  }
  constexpr bool ok() const { return ok_; }
  constexpr size_t size() const { return n_; }

 private:
  char* buf_;
  size_t cap_;
  size_t n_ = 0;
  bool ok_ = true;
};

}  // namespace words_detail

// 1/256 LSB in units of 1e-8 LSB: exact (1/256 = 0.00390625).
inline constexpr uint64_t kQ8InUnitsOf1e8 = 390625;

// The next whitespace-separated word of *p (advanced past it); false at the end.
constexpr bool NextWord(const char*& p, Word& w) {
  while (words_detail::IsSpace(*p)) ++p;
  if (*p == '\0') return false;
  const char* start = p;
  while (*p != '\0' && !words_detail::IsSpace(*p)) ++p;
  const size_t len = static_cast<size_t>(p - start);
  size_t eq = 0;
  while (eq < len && start[eq] != '=') ++eq;
  w.key = start;
  w.key_len = eq;
  w.value = eq < len ? start + eq + 1 : nullptr;
  w.value_len = eq < len ? len - eq - 1 : 0;
  return true;
}

constexpr bool WordIs(const Word& w, const char* key) { return words_detail::Equal(w.key, w.key_len, key); }

enum class WordResult : uint8_t { kOk, kUnknownKey, kBadValue };

// Applies one word to p (emitter= appends). kBadValue sets *error to a static
// text naming the key; kUnknownKey leaves the word to the caller (the
// firmware's board words).
constexpr WordResult ApplyReceiverWord(const Word& w, ReceiverParams& p, const char** error) {
  using words_detail::Equal;
  using words_detail::ParseDecimal;
  using words_detail::ParseUnsigned;
  const char* v = w.value;
  const size_t vn = w.value_len;
  const auto bad = [&](const char* text) {
    *error = text;
    return WordResult::kBadValue;
  };
  if (v == nullptr) return bad("config: word without '=' (expected key=value)");
  uint32_t u = 0;
  int64_t d = 0;
  if (WordIs(w, "method")) {
    for (uint8_t m = 0; m < kMethodCount; ++m) {
      if (Equal(v, vn, MethodName(static_cast<Method>(m)))) {
        p.method = static_cast<Method>(m);
        return WordResult::kOk;
      }
    }
    return bad("config: method must be iq, goertzel, fft, bpf or cdma");
  }
  if (WordIs(w, "fs")) {
    if (!ParseUnsigned(v, vn, u) || u == 0) return bad("config: fs must be a positive integer (Hz)");
    p.sample_rate_hz = u;
  } else if (WordIs(w, "window")) {
    if (!ParseUnsigned(v, vn, u)) return bad("config: window must be an integer");
    p.window_samples = u;
  } else if (WordIs(w, "taper")) {
    if (!ParseDecimal(v, vn, 3, false, d) || d > 1000) return bad("config: taper must be a fraction in 0..1 (3 decimals)");
    p.taper_permille = static_cast<uint16_t>(d);
  } else if (WordIs(w, "estimator")) {
    if (Equal(v, vn, "coherent")) p.estimator = impact::Estimator::kCoherent;
    else if (Equal(v, vn, "magnitude")) p.estimator = impact::Estimator::kMagnitude;
    else return bad("config: estimator must be coherent or magnitude");
  } else if (WordIs(w, "min_snr_db")) {
    if (!ParseDecimal(v, vn, 2, true, d) || d < kSnrThresholdOffCb || d > kMaxSnrThresholdCb)
      return bad("config: min_snr_db must be in -99.99..200 (2 decimals)");
    p.min_snr_cb = static_cast<int16_t>(d);
  } else if (WordIs(w, "min_amplitude_lsb")) {
    if (!ParseDecimal(v, vn, 8, false, d)) return bad("config: min_amplitude_lsb must be a number >= 0 (8 decimals)");
    // Nearest 1/256 (never exactly half-way for 8 decimals).
    const uint64_t q8 = (static_cast<uint64_t>(d) * 256 + 50000000) / 100000000;
    if (q8 > 0xFFFFFFFFu) return bad("config: min_amplitude_lsb must be below 2^24");
    p.min_amplitude_q8 = static_cast<uint32_t>(q8);
  } else if (WordIs(w, "detection_pfa")) {
    if (!ParseDecimal(v, vn, 15, false, d) || d == 0 || d > static_cast<int64_t>(impact::kPfaUnitsPerOne))
      return bad("config: detection_pfa must be a probability in 1e-15..1 (a decimal, 15 places)");
    p.detection_pfa_fe15 = static_cast<uint64_t>(d);
  } else if (WordIs(w, "interference")) {
    if (Equal(v, vn, "on")) p.interference_test = true;
    else if (Equal(v, vn, "off")) p.interference_test = false;
    else return bad("config: interference must be on or off");
  } else if (WordIs(w, "adc_bits")) {
    if (!ParseUnsigned(v, vn, u) || u < 2 || u > 16) return bad("config: adc_bits must be in 2..16");
    p.adc_bits = static_cast<uint8_t>(u);
  } else if (WordIs(w, "psd_mm") || WordIs(w, "psd_x_mm") || WordIs(w, "psd_y_mm")) {
    if (!ParseDecimal(v, vn, 6, false, d) || d == 0 || d > kMaxPsdLengthNm)
      return bad("config: psd size must be a length in (0, 1000] mm (6 decimals)");
    if (!WordIs(w, "psd_y_mm")) p.psd_x_nm = static_cast<uint32_t>(d);
    if (!WordIs(w, "psd_x_mm")) p.psd_y_nm = static_cast<uint32_t>(d);
  } else if (WordIs(w, "kasami_bits")) {
    if (!ParseUnsigned(v, vn, u) || u > 255 || !KasamiBitsValid(static_cast<uint8_t>(u)))
      return bad("config: kasami_bits must be 4, 6, 8, 10 or 12");
    p.kasami_bits = static_cast<uint8_t>(u);
  } else if (WordIs(w, "emitter")) {
    if (p.num_emitters >= demod::kMaxEmitters) return bad("config: more than 8 emitters");
    size_t c1 = 0;
    while (c1 < vn && v[c1] != ':') ++c1;
    size_t c2 = c1 + 1;
    while (c2 < vn && v[c2] != ':') ++c2;
    uint32_t index = 0;
    if (c1 >= vn || !ParseUnsigned(v, c1, u) || u > 0xFFFF || !ParseDecimal(v + c1 + 1, c2 - c1 - 1, 3, false, d) ||
        d > static_cast<int64_t>(kMaxFrequencyMhz) ||
        (c2 < vn && (!ParseUnsigned(v + c2 + 1, vn - c2 - 1, index) || index > 0xFFFF)))
      return bad("config: emitter must be ID:FREQ_HZ[:KASAMI_INDEX] (FREQ_HZ up to 3 decimals)");
    EmitterParams& e = p.emitter[p.num_emitters++];
    e.id = static_cast<uint16_t>(u);
    e.frequency_mhz = static_cast<uint32_t>(d);
    e.kasami_index = static_cast<uint16_t>(index);
  } else {
    return WordResult::kUnknownKey;
  }
  return WordResult::kOk;
}

// A whole text of receiver words (nothing else) onto p (defaults for absent
// keys). Does not Validate(): the caller does, once all words are in.
constexpr bool ParseReceiverWords(const char* text, ReceiverParams& p, const char** error) {
  Word w;
  while (NextWord(text, w)) {
    const WordResult r = ApplyReceiverWord(w, p, error);
    if (r == WordResult::kUnknownKey) {
      *error = "config: unknown key";
      return false;
    }
    if (r != WordResult::kOk) return false;
  }
  return true;
}

// The canonical words of p (every key; thresholds and adc_bits only when not
// at their defaults, kasami parameters only for cdma), space-separated,
// NUL-terminated. Returns the length, or 0 if cap is too small.
constexpr size_t WriteReceiverWords(const ReceiverParams& p, char* out, size_t cap) {
  words_detail::Writer w(out, cap);
  w.Put("method=").Put(MethodName(p.method));
  w.Put(" fs=").PutUnsigned(p.sample_rate_hz);
  w.Put(" window=").PutUnsigned(p.window_samples);
  w.Put(" taper=").PutDecimal(p.taper_permille, 3);
  w.Put(" estimator=").Put(EstimatorName(p.estimator));
  if (p.min_snr_cb != kSnrThresholdOffCb) w.Put(" min_snr_db=").PutDecimal(p.min_snr_cb, 2);
  if (p.min_amplitude_q8 != 0)
    w.Put(" min_amplitude_lsb=").PutDecimal(static_cast<int64_t>(p.min_amplitude_q8 * kQ8InUnitsOf1e8), 8);
  if (p.detection_pfa_fe15 != impact::kDefaultPfaUnits)
    w.Put(" detection_pfa=").PutDecimal(static_cast<int64_t>(p.detection_pfa_fe15), 15);
  if (!p.interference_test) w.Put(" interference=off");
  if (p.adc_bits != 16) w.Put(" adc_bits=").PutUnsigned(p.adc_bits);
  w.Put(" psd_x_mm=").PutDecimal(p.psd_x_nm, 6);
  w.Put(" psd_y_mm=").PutDecimal(p.psd_y_nm, 6);
  const bool cdma = p.method == Method::kCdma;
  if (cdma) w.Put(" kasami_bits=").PutUnsigned(p.kasami_bits);
  for (size_t k = 0; k < p.num_emitters && k < demod::kMaxEmitters; ++k) {
    w.Put(" emitter=").PutUnsigned(p.emitter[k].id).PutChar(':').PutDecimal(p.emitter[k].frequency_mhz, 3);
    if (cdma) w.PutChar(':').PutUnsigned(p.emitter[k].kasami_index);
  }
  return w.ok() ? w.size() : 0;
}

}  // namespace vlp::config
