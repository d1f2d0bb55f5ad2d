#include "vlp/config/receiver_config.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "vlp/common/error.h"
#include "vlp/demod/bank_config.h"
#include "vlp/nco/nco.h"

namespace vlp::config {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Reads one table's keys: each must be known; required ones must be there.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string context, const std::string& file)
      : t_(t), context_(std::move(context)), file_(file) {}

  void Allow(std::initializer_list<const char*> keys) {
    for (const auto& [key, value] : t_) {
      bool known = false;
      for (const char* k : keys) known |= key.str() == k;
      if (!known) Fail(value, "unknown key '" + Qualified(std::string(key.str())) + "'");
    }
  }

  const toml::node* Get(const char* key, bool required) const {
    const toml::node* n = t_.get(key);
    if (!n && required) throw Error(file_, "missing key '" + Qualified(key) + "'");
    return n;
  }

  double Number(const char* key) const { return NumberOr(key, true).value(); }
  std::optional<double> NumberOr(const char* key, bool required) const {
    const toml::node* n = Get(key, required);
    if (!n) return std::nullopt;
    const auto v = n->value<double>();
    if (!v || !(n->is_number())) Fail(*n, "'" + Qualified(key) + "' must be a number");
    if (!std::isfinite(*v)) Fail(*n, "'" + Qualified(key) + "' must be finite");
    return v;
  }

  std::optional<int64_t> IntegerOr(const char* key, bool required) const {
    const toml::node* n = Get(key, required);
    if (!n) return std::nullopt;
    if (!n->is_integer()) Fail(*n, "'" + Qualified(key) + "' must be an integer");
    return n->value<int64_t>();
  }

  std::optional<std::string> StringOr(const char* key, bool required) const {
    const toml::node* n = Get(key, required);
    if (!n) return std::nullopt;
    if (!n->is_string()) Fail(*n, "'" + Qualified(key) + "' must be a string");
    return n->value<std::string>();
  }

  [[noreturn]] void Fail(const toml::node& n, const std::string& problem) const {
    throw Error(file_, problem + " (line " + std::to_string(n.source().begin.line) + ")");
  }

 private:
  std::string Qualified(const std::string& key) const {
    return context_.empty() ? key : context_ + "." + key;
  }
  const toml::table& t_;
  std::string context_;
  const std::string& file_;
};

}  // namespace

const char* MethodName(Method m) {
  switch (m) {
    case Method::kIq: return "iq";
    case Method::kGoertzel: return "goertzel";
    case Method::kFft: return "fft";
    case Method::kBpf: return "bpf";
  }
  return "?";
}

ReceiverFile ParseReceiverConfig(const std::string& text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw Error(name, "TOML error at line " + std::to_string(e.source().begin.line) + ": " +
                          std::string(e.description()));
  }
  ReceiverFile f;
  f.path = name;
  TableReader top(root, "", name);
  top.Allow({"sample_rate_hz", "window_samples", "method", "window_taper", "impact_estimator", "min_snr_db",
             "min_amplitude_lsb", "adc", "psd", "emitter"});
  f.sample_rate_hz = top.NumberOr("sample_rate_hz", false);
  if (f.sample_rate_hz && *f.sample_rate_hz <= 0) top.Fail(*root.get("sample_rate_hz"), "sample_rate_hz must be positive");
  const int64_t window = *top.IntegerOr("window_samples", true);
  if (window < demod::kMinWindowSamples || window > demod::kMaxWindowSamples)
    top.Fail(*root.get("window_samples"), "window_samples = " + std::to_string(window) + " is outside " +
                                              std::to_string(demod::kMinWindowSamples) + ".." +
                                              std::to_string(demod::kMaxWindowSamples));
  f.window_samples = static_cast<uint32_t>(window);
  const std::string method = *top.StringOr("method", true);
  if (method == "iq") f.method = Method::kIq;
  else if (method == "goertzel") f.method = Method::kGoertzel;
  else if (method == "fft") f.method = Method::kFft;
  else if (method == "bpf") f.method = Method::kBpf;
  else top.Fail(*root.get("method"), "method '" + method + "' is not one of iq, goertzel, fft, bpf");
  if (const auto est = top.StringOr("impact_estimator", false)) {
    if (*est == "coherent") f.estimator = impact::Estimator::kCoherent;
    else if (*est == "magnitude") f.estimator = impact::Estimator::kMagnitude;
    else top.Fail(*root.get("impact_estimator"), "impact_estimator '" + *est + "' is not coherent or magnitude");
  }
  if (const auto taper = top.NumberOr("window_taper", false)) {
    if (*taper < 0 || *taper > 1) top.Fail(*root.get("window_taper"), "window_taper must be in 0..1");
    f.window_taper = *taper;
  }
  f.min_snr_db = top.NumberOr("min_snr_db", false);
  f.min_amplitude_lsb = top.NumberOr("min_amplitude_lsb", false);
  if (f.min_amplitude_lsb && *f.min_amplitude_lsb < 0)
    top.Fail(*root.get("min_amplitude_lsb"), "min_amplitude_lsb must not be negative");

  if (const toml::node* adc = root.get("adc")) {
    if (!adc->is_table()) top.Fail(*adc, "'adc' must be a table");
    TableReader r(*adc->as_table(), "adc", name);
    r.Allow({"bits"});
    const int64_t bits = *r.IntegerOr("bits", true);
    if (bits < 2 || bits > 16) r.Fail(*adc->as_table()->get("bits"), "adc.bits must be in 2..16");
    f.adc_bits = static_cast<int>(bits);
  }

  const toml::node* psd = top.Get("psd", true);
  if (!psd->is_table()) top.Fail(*psd, "'psd' must be a table");
  TableReader p(*psd->as_table(), "psd", name);
  p.Allow({"length_x_mm", "length_y_mm"});
  f.length_x_mm = p.Number("length_x_mm");
  f.length_y_mm = p.Number("length_y_mm");
  for (const char* k : {"length_x_mm", "length_y_mm"}) {
    const double v = *psd->as_table()->get(k)->value<double>();
    if (v <= 0 || v > 1000) p.Fail(*psd->as_table()->get(k), std::string("psd.") + k + " must be in (0, 1000] mm");
  }

  const toml::node* emitters = top.Get("emitter", true);
  const toml::array* list = emitters->as_array();
  if (!list || !list->is_array_of_tables()) top.Fail(*emitters, "'emitter' must be an array of tables ([[emitter]])");
  if (list->empty()) top.Fail(*emitters, "no [[emitter]] entries");
  if (list->size() > demod::kMaxEmitters)
    top.Fail(*emitters, std::to_string(list->size()) + " emitters; the bank holds at most 8");
  std::set<int64_t> ids;
  for (const toml::node& e : *list) {
    TableReader r(*e.as_table(), "emitter", name);
    r.Allow({"id", "frequency_hz"});
    const int64_t id = *r.IntegerOr("id", true);
    if (id < 0 || id > 65535) r.Fail(*e.as_table()->get("id"), "emitter.id must be in 0..65535");
    if (!ids.insert(id).second) r.Fail(*e.as_table()->get("id"), "emitter id " + std::to_string(id) + " appears twice");
    const double hz = r.Number("frequency_hz");
    if (hz <= 0) r.Fail(*e.as_table()->get("frequency_hz"), "emitter " + std::to_string(id) + ": frequency_hz must be positive");
    f.emitters.push_back({static_cast<uint16_t>(id), hz});
  }
  return f;
}

ReceiverFile LoadReceiverConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return ParseReceiverConfig(s.str(), path);
}

ReceiverConfig BuildReceiverConfig(const ReceiverFile& f, double fs) {
  if (f.sample_rate_hz && *f.sample_rate_hz != fs)
    throw Error(f.path, "sample_rate_hz = " + Num(*f.sample_rate_hz) + " does not match the capture's " +
                            Num(fs) + " Hz");
  ReceiverConfig c;
  c.bank.window_samples = f.window_samples;
  c.bank.taper_permille = static_cast<uint16_t>(std::lround(f.window_taper * 1000));
  c.bank.num_emitters = static_cast<uint8_t>(f.emitters.size());
  const double min_spacing = 2 * fs / f.window_samples;
  for (size_t k = 0; k < f.emitters.size(); ++k) {
    const EmitterEntry& e = f.emitters[k];
    if (e.frequency_hz >= fs / 2)
      throw Error(f.path, "emitter " + std::to_string(e.id) + ": " + Num(e.frequency_hz) +
                              " Hz is at or above fs/2 = " + Num(fs / 2) + " Hz");
    for (size_t j = 0; j < k; ++j) {
      if (std::fabs(e.frequency_hz - f.emitters[j].frequency_hz) < min_spacing)
        throw Error(f.path, "emitters " + std::to_string(f.emitters[j].id) + " and " + std::to_string(e.id) +
                                " are " + Num(std::fabs(e.frequency_hz - f.emitters[j].frequency_hz)) +
                                " Hz apart, closer than 2*fs/N = " + Num(min_spacing) + " Hz");
    }
    c.bank.emitter[k].id = e.id;
    c.bank.emitter[k].frequency_word = nco::FrequencyWord(e.frequency_hz, fs);
  }
  if (f.adc_bits) {
    c.bank.clip_low = static_cast<int16_t>(-(1 << (*f.adc_bits - 1)));
    c.bank.clip_high = static_cast<int16_t>((1 << (*f.adc_bits - 1)) - 1);
  }
  // The word-level checks of the core (the same the firmware runs).
  const demod::ConfigStatus status = demod::Validate(c.bank);
  if (status != demod::ConfigStatus::kOk) throw Error(f.path, demod::ConfigStatusText(status));
  c.half_length_x_nm = static_cast<int32_t>(std::lround(f.length_x_mm * 1e6 / 2));
  c.half_length_y_nm = static_cast<int32_t>(std::lround(f.length_y_mm * 1e6 / 2));
  c.estimator = f.estimator;
  if (f.min_amplitude_lsb) c.min_amplitude_q8 = static_cast<uint32_t>(std::lround(std::fmin(*f.min_amplitude_lsb * 256, 4e9)));
  if (f.min_snr_db) c.min_snr_cb = static_cast<int16_t>(std::lround(std::fmax(-9999, std::fmin(*f.min_snr_db * 100, 20000))));
  return c;
}

}  // namespace vlp::config
