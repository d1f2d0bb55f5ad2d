#include "app_config.h"

#include "vlp/nco/nco.h"

namespace vlp::firmware {
namespace {

bool Equal(const char* a, size_t n, const char* b) {
  size_t i = 0;
  for (; i < n; ++i)
    if (b[i] == '\0' || a[i] != b[i]) return false;
  return b[i] == '\0';
}

bool ParseUnsigned(const char* s, size_t n, uint32_t& out) {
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

// "123.456" -> 123456 (units of 10^-decimals); at most `decimals` decimals.
bool ParseDecimal(const char* s, size_t n, int decimals, uint64_t& out) {
  uint64_t v = 0;
  int frac = -1;
  size_t digits = 0;
  for (size_t i = 0; i < n; ++i) {
    if (s[i] == '.' && frac < 0) {
      frac = 0;
      continue;
    }
    if (s[i] < '0' || s[i] > '9') return false;
    if (frac >= 0 && ++frac > decimals) return false;
    v = v * 10 + static_cast<uint64_t>(s[i] - '0');
    if (v > (uint64_t{1} << 40)) return false;
    ++digits;
  }
  if (digits == 0) return false;
  for (int f = frac < 0 ? 0 : frac; f < decimals; ++f) v *= 10;
  out = v;
  return true;
}

void CopyPath(const char* s, size_t n, char* dst, size_t cap) {
  const size_t m = n < cap - 1 ? n : cap - 1;
  for (size_t i = 0; i < m; ++i) dst[i] = s[i];
  dst[m] = '\0';
}

}  // namespace

bool ParseAppConfig(const char* text, AppConfig& c, const char** error) {
  const char* p = text;
  while (*p != '\0') {
    while (*p == ' ' || *p == '\t' || *p == '\n') ++p;
    if (*p == '\0') break;
    const char* word = p;
    while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\n') ++p;
    const size_t len = static_cast<size_t>(p - word);
    size_t eq = 0;
    while (eq < len && word[eq] != '=') ++eq;
    if (eq == len) {
      *error = "config: word without '=' (expected key=value)";
      return false;
    }
    const char* v = word + eq + 1;
    const size_t vn = len - eq - 1;
    uint32_t u = 0;
    uint64_t d = 0;
    if (Equal(word, eq, "method")) {
      if (Equal(v, vn, "iq")) c.method = protocol::Method::kIq;
      else if (Equal(v, vn, "goertzel")) c.method = protocol::Method::kGoertzel;
      else { *error = "config: method must be iq or goertzel"; return false; }
    } else if (Equal(word, eq, "fs")) {
      if (!ParseUnsigned(v, vn, c.sample_rate_hz) || c.sample_rate_hz == 0) { *error = "config: fs must be a positive integer (Hz)"; return false; }
    } else if (Equal(word, eq, "window")) {
      if (!ParseUnsigned(v, vn, c.window_samples)) { *error = "config: window must be an integer"; return false; }
    } else if (Equal(word, eq, "taper")) {
      if (!ParseDecimal(v, vn, 3, d) || d > 1000) { *error = "config: taper must be a fraction in 0..1 (3 decimals)"; return false; }
      c.taper_permille = static_cast<uint16_t>(d);
    } else if (Equal(word, eq, "emitter")) {
      size_t colon = 0;
      while (colon < vn && v[colon] != ':') ++colon;
      if (c.num_emitters >= demod::kMaxEmitters) { *error = "config: more than 8 emitters"; return false; }
      if (colon == vn || !ParseUnsigned(v, colon, u) || u > 0xFFFF ||
          !ParseDecimal(v + colon + 1, vn - colon - 1, 3, d) || d > 0xFFFFFFFFu) {
        *error = "config: emitter must be ID:FREQ_HZ (up to 3 decimals)";
        return false;
      }
      c.emitter_id[c.num_emitters] = static_cast<uint16_t>(u);
      c.emitter_frequency_mhz[c.num_emitters] = static_cast<uint32_t>(d);
      ++c.num_emitters;
    } else if (Equal(word, eq, "psd_mm") || Equal(word, eq, "psd_x_mm") || Equal(word, eq, "psd_y_mm")) {
      if (!ParseDecimal(v, vn, 6, d) || d == 0 || d > 2000000000u) { *error = "config: psd size must be a positive length in mm"; return false; }
      if (!Equal(word, eq, "psd_y_mm")) c.psd_x_nm = static_cast<int32_t>(d);
      if (!Equal(word, eq, "psd_x_mm")) c.psd_y_nm = static_cast<int32_t>(d);
    } else if (Equal(word, eq, "adc_bits")) {
      if (!ParseUnsigned(v, vn, u) || u < 2 || u > 16) { *error = "config: adc_bits must be in 2..16"; return false; }
      c.adc_bits = static_cast<uint8_t>(u);
    } else if (Equal(word, eq, "capture")) {
      CopyPath(v, vn, c.capture, sizeof(c.capture));
    } else if (Equal(word, eq, "out")) {
      CopyPath(v, vn, c.out, sizeof(c.out));
    } else if (Equal(word, eq, "dma_rate_percent")) {
      if (!ParseUnsigned(v, vn, c.dma_rate_percent) || c.dma_rate_percent == 0) { *error = "config: dma_rate_percent must be a positive integer"; return false; }
    } else if (Equal(word, eq, "link_bytes_per_block")) {
      if (!ParseUnsigned(v, vn, c.link_bytes_per_block)) { *error = "config: link_bytes_per_block must be an integer"; return false; }
    } else if (Equal(word, eq, "config_every")) {
      if (!ParseUnsigned(v, vn, c.config_every) || c.config_every == 0) { *error = "config: config_every must be a positive integer"; return false; }
    } else if (Equal(word, eq, "can")) {
      if (Equal(v, vn, "off")) c.can = CanMode::kOff;
      else if (Equal(v, vn, "classic")) c.can = CanMode::kClassic;
      else if (Equal(v, vn, "fd")) c.can = CanMode::kFd;
      else { *error = "config: can must be off, classic or fd"; return false; }
    } else {
      *error = "config: unknown key";
      return false;
    }
  }
  return true;
}

ReceiverConfig MakeReceiverConfig(const AppConfig& c) {
  ReceiverConfig r;
  r.bank.window_samples = c.window_samples;
  r.bank.taper_permille = c.taper_permille;
  r.bank.num_emitters = c.num_emitters;
  for (size_t k = 0; k < c.num_emitters; ++k) {
    r.bank.emitter[k].id = c.emitter_id[k];
    // mHz / 1000 is the double nearest to the decimal text: what a correctly
    // rounded parser (replay's TOML reader) gives for frequency_hz.
    const double f = static_cast<double>(c.emitter_frequency_mhz[k]) / 1000.0;
    r.bank.emitter[k].frequency_word = nco::FrequencyWord(f, static_cast<double>(c.sample_rate_hz));
  }
  // As replay: round(L / 2).
  r.half_length_x_nm = (c.psd_x_nm + 1) / 2;
  r.half_length_y_nm = (c.psd_y_nm + 1) / 2;
  if (c.adc_bits < 16) {
    r.bank.clip_low = static_cast<int16_t>(-(1 << (c.adc_bits - 1)));
    r.bank.clip_high = static_cast<int16_t>((1 << (c.adc_bits - 1)) - 1);
  }
  return r;
}

protocol::StreamConfig MakeStreamConfig(const AppConfig& c) {
  protocol::StreamConfig s;
  s.sample_rate_hz = c.sample_rate_hz;
  s.window_samples = c.window_samples;
  s.method = c.method;
  s.num_emitters = c.num_emitters;
  for (size_t k = 0; k < c.num_emitters; ++k) s.emitter[k] = {c.emitter_id[k], c.emitter_frequency_mhz[k]};
  return s;
}

}  // namespace vlp::firmware
