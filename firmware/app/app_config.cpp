#include "app_config.h"

#include "vlp/config/config_words.h"

namespace vlp::firmware {
namespace {

bool ParseUnsigned(const config::Word& w, uint32_t& out) {
  return config::words_detail::ParseUnsigned(w.value, w.value_len, out);
}

bool ValueIs(const config::Word& w, const char* s) { return config::words_detail::Equal(w.value, w.value_len, s); }

void CopyPath(const config::Word& w, char* dst, size_t cap) {
  const size_t m = w.value_len < cap - 1 ? w.value_len : cap - 1;
  for (size_t i = 0; i < m; ++i) dst[i] = w.value[i];
  dst[m] = '\0';
}

// The board's words; false with *error set when the word is bad or unknown.
bool ApplyBoardWord(const config::Word& w, AppConfig& c, const char** error) {
  using config::WordIs;
  if (WordIs(w, "capture")) {
    CopyPath(w, c.capture, sizeof(c.capture));
  } else if (WordIs(w, "out")) {
    CopyPath(w, c.out, sizeof(c.out));
  } else if (WordIs(w, "dma_rate_percent")) {
    if (!ParseUnsigned(w, c.dma_rate_percent) || c.dma_rate_percent == 0) return *error = "config: dma_rate_percent must be a positive integer", false;
  } else if (WordIs(w, "link_bytes_per_block")) {
    if (!ParseUnsigned(w, c.link_bytes_per_block)) return *error = "config: link_bytes_per_block must be an integer", false;
  } else if (WordIs(w, "config_every")) {
    if (!ParseUnsigned(w, c.config_every) || c.config_every == 0) return *error = "config: config_every must be a positive integer", false;
  } else if (WordIs(w, "can")) {
    if (ValueIs(w, "off")) c.can = CanMode::kOff;
    else if (ValueIs(w, "classic")) c.can = CanMode::kClassic;
    else if (ValueIs(w, "fd")) c.can = CanMode::kFd;
    else return *error = "config: can must be off, classic or fd", false;
  } else {
    return *error = "config: unknown key", false;
  }
  return true;
}

}  // namespace

bool ParseAppConfig(const char* text, AppConfig& c, const char** error) {
  config::Word w;
  while (config::NextWord(text, w)) {
    const config::WordResult r = config::ApplyReceiverWord(w, c, error);
    if (r == config::WordResult::kBadValue) return false;
    if (r == config::WordResult::kUnknownKey && !ApplyBoardWord(w, c, error)) return false;
  }
  if (c.method != config::Method::kIq && c.method != config::Method::kGoertzel)
    return *error = "config: method must be iq or goertzel on the receiver (the others run in vlp replay)", false;
  return true;
}

ReceiverConfig MakeReceiverConfig(const AppConfig& c) { return config::ToReceiverConfig(c); }

protocol::StreamConfig MakeStreamConfig(const AppConfig& c) {
  protocol::StreamConfig s;
  s.sample_rate_hz = c.sample_rate_hz;
  s.window_samples = c.window_samples;
  s.method = c.method == config::Method::kGoertzel ? protocol::Method::kGoertzel : protocol::Method::kIq;
  s.num_emitters = c.num_emitters;
  for (size_t k = 0; k < c.num_emitters; ++k) s.emitter[k] = {c.emitter[k].id, c.emitter[k].frequency_mhz};
  return s;
}

}  // namespace vlp::firmware
