#include "vlp/config/receiver_toml.h"

#include <cmath>
#include <set>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/number_format.h"
#include "vlp/config/config_words.h"

namespace vlp::config {
namespace {

// The exact decimal of v units of 10^-decimals (config_words' formatting).
std::string Decimal(int64_t v, int decimals) {
  char buf[32];
  words_detail::Writer w(buf, sizeof buf);
  w.PutDecimal(v, decimals);
  return buf;
}

// x rounded to the nearest multiple of 1/scale, halves away from zero.
int64_t Nearest(double x, double scale) { return std::llround(x * scale); }

}  // namespace

ReceiverToml ReadReceiverToml(const TomlDocument& doc) {
  const TomlTable top = doc.Root();
  ReceiverToml f;
  f.path = doc.name();
  ReceiverParams& p = f.params;
  if (const auto fs = top.OptionalNumber("sample_rate_hz", 1, 4294967295.0)) {
    if (*fs != std::floor(*fs)) top.Fail("sample_rate_hz", NumberForMessage(*fs) + " is not a whole number of Hz");
    p.sample_rate_hz = static_cast<uint32_t>(*fs);
    f.sample_rate_given = true;
  }
  p.window_samples = static_cast<uint32_t>(top.Integer("window_samples", demod::kMinWindowSamples, demod::kMaxWindowSamples));
  p.method = top.Choice<Method>("method", {{"iq", Method::kIq},
                                           {"goertzel", Method::kGoertzel},
                                           {"fft", Method::kFft},
                                           {"bpf", Method::kBpf},
                                           {"cdma", Method::kCdma}});
  if (const auto taper = top.OptionalNumber("window_taper", 0, 1))
    p.taper_permille = static_cast<uint16_t>(Nearest(*taper, 1000));
  if (const auto e = top.OptionalChoice<impact::Estimator>(
          "impact_estimator", {{"coherent", impact::Estimator::kCoherent}, {"magnitude", impact::Estimator::kMagnitude}}))
    p.estimator = *e;
  if (const auto snr = top.OptionalNumber("min_snr_db", kSnrThresholdOffCb / 100.0, kMaxSnrThresholdCb / 100.0))
    p.min_snr_cb = static_cast<int16_t>(Nearest(*snr, 100));
  if (const auto amp = top.OptionalNumber("min_amplitude_lsb", 0, 4294967295.0 / 256))
    p.min_amplitude_q8 = static_cast<uint32_t>(Nearest(*amp, 256));
  if (const auto pfa = top.OptionalNumber("detection_pfa", 1e-15, 1))
    p.detection_pfa_fe15 = static_cast<uint64_t>(Nearest(*pfa, static_cast<double>(impact::kPfaUnitsPerOne)));
  if (const auto test = top.OptionalBool("interference_test")) p.interference_test = *test;
  if (const auto adc = top.OptionalTable("adc")) {
    p.adc_bits = static_cast<uint8_t>(adc->Integer("bits", 2, 16));
    adc->Finish();
  }
  const TomlTable psd = top.Table("psd");
  for (const auto& [key, nm] : {std::pair{"length_x_mm", &p.psd_x_nm}, std::pair{"length_y_mm", &p.psd_y_nm}}) {
    const double mm = psd.Number(key, 0, kMaxPsdLengthNm / 1e6);
    *nm = static_cast<uint32_t>(Nearest(mm, 1e6));
    if (*nm == 0) psd.Fail(key, NumberForMessage(mm) + " mm is not above 0 (nearest nm)");
  }
  psd.Finish();
  const bool cdma = p.method == Method::kCdma;
  if (const auto t = top.OptionalTable("cdma")) {
    if (!cdma) top.Fail("cdma", "[cdma] goes only with method = \"cdma\"");
    const int64_t bits = t->Integer("kasami_bits", kMinKasamiBits, kMaxKasamiBits);
    if (bits % 2 != 0) t->Fail("kasami_bits", std::to_string(bits) + " is odd (small Kasami sets need an even number of bits)");
    p.kasami_bits = static_cast<uint8_t>(bits);
    t->Finish();
  } else if (cdma) {
    top.FailTable("method \"cdma\" needs a [cdma] table with kasami_bits");
  }
  const auto emitters = top.TableArray("emitter");
  if (emitters.empty()) top.Fail("emitter", "no [[emitter]] entries");
  if (emitters.size() > demod::kMaxEmitters)
    top.Fail("emitter", std::to_string(emitters.size()) + " emitters; the bank holds at most 8");
  std::set<int64_t> ids;
  for (const TomlTable& t : emitters) {
    EmitterParams& e = p.emitter[p.num_emitters++];
    const int64_t id = t.Integer("id", 0, 65535);
    if (!ids.insert(id).second) t.Fail("id", "emitter id " + std::to_string(id) + " appears twice");
    e.id = static_cast<uint16_t>(id);
    const double hz = t.Number("frequency_hz", 0, kMaxFrequencyMhz / 1000.0);
    const int64_t mhz = Nearest(hz, 1000);
    if (static_cast<double>(mhz) / 1000.0 != hz)
      t.Fail("frequency_hz", NumberForMessage(hz) + " is not a whole number of mHz (3 decimals at most)");
    if (mhz == 0) t.Fail("frequency_hz", "must be above 0");
    e.frequency_mhz = static_cast<uint32_t>(mhz);
    if (cdma) {
      e.kasami_index = static_cast<uint16_t>(t.Integer("kasami_index", 0, 65535));
    } else if (t.Has("kasami_index")) {
      t.Fail("kasami_index", "goes only with method = \"cdma\"");
    }
    t.Finish();
  }
  top.Finish();
  return f;
}

ReceiverToml ParseReceiverToml(const std::string& text, const std::string& name) {
  return ReadReceiverToml(TomlDocument::Parse(text, name));
}

ReceiverToml LoadReceiverToml(const std::string& path) { return ReadReceiverToml(TomlDocument::Load(path)); }

void CheckParams(const ReceiverParams& p, const std::string& file) {
  const ParamsStatus status = Validate(p);
  if (status == ParamsStatus::kOk) return;
  const double fs = p.sample_rate_hz;
  const auto hz = [&](size_t k) { return FrequencyHz(p.emitter[k]); };
  const auto id = [&](size_t k) { return std::to_string(p.emitter[k].id); };
  switch (status) {
    case ParamsStatus::kFrequencyAboveNyquist:
      for (size_t k = 0; k < p.num_emitters; ++k)
        if (hz(k) >= fs / 2)
          throw Error(file, "emitter " + id(k) + ": " + NumberForMessage(hz(k)) + " Hz is at or above fs/2 = " + NumberForMessage(fs / 2) + " Hz");
      break;
    case ParamsStatus::kEmittersTooClose: {
      const double min_spacing = 2 * fs / p.window_samples;
      for (size_t k = 0; k < p.num_emitters; ++k)
        for (size_t j = 0; j < k; ++j)
          if (std::fabs(hz(k) - hz(j)) < min_spacing)
            throw Error(file, "emitters " + id(j) + " and " + id(k) + " are " + NumberForMessage(std::fabs(hz(k) - hz(j))) +
                                  " Hz apart, closer than 2*fs/N = " + NumberForMessage(min_spacing) + " Hz");
      break;
    }
    case ParamsStatus::kWindowTooShort:
    case ParamsStatus::kWindowTooLong:
      throw Error(file, "window_samples = " + std::to_string(p.window_samples) + " is outside " +
                            std::to_string(demod::kMinWindowSamples) + ".." + std::to_string(demod::kMaxWindowSamples));
    default: break;
  }
  throw Error(file, ParamsStatusText(status));
}

std::string ReceiverTomlText(const ReceiverParams& p) {
  std::ostringstream s;
  s << "sample_rate_hz = " << p.sample_rate_hz << '\n';
  s << "window_samples = " << p.window_samples << '\n';
  s << "method = \"" << MethodName(p.method) << "\"\n";
  s << "window_taper = " << Decimal(p.taper_permille, 3) << '\n';
  s << "impact_estimator = \"" << EstimatorName(p.estimator) << "\"\n";
  if (p.min_snr_cb != kSnrThresholdOffCb) s << "min_snr_db = " << Decimal(p.min_snr_cb, 2) << '\n';
  if (p.min_amplitude_q8 != 0)
    s << "min_amplitude_lsb = " << Decimal(static_cast<int64_t>(p.min_amplitude_q8 * kQ8InUnitsOf1e8), 8) << '\n';
  if (p.detection_pfa_fe15 != impact::kDefaultPfaUnits)
    s << "detection_pfa = " << Decimal(static_cast<int64_t>(p.detection_pfa_fe15), 15) << '\n';
  if (!p.interference_test) s << "interference_test = false\n";
  if (p.adc_bits != 16) s << "[adc]\nbits = " << static_cast<int>(p.adc_bits) << '\n';
  s << "[psd]\n";
  s << "length_x_mm = " << Decimal(p.psd_x_nm, 6) << '\n';
  s << "length_y_mm = " << Decimal(p.psd_y_nm, 6) << '\n';
  const bool cdma = p.method == Method::kCdma;
  if (cdma) s << "[cdma]\nkasami_bits = " << static_cast<int>(p.kasami_bits) << '\n';
  for (size_t k = 0; k < p.num_emitters && k < demod::kMaxEmitters; ++k) {
    s << "[[emitter]]\n";
    s << "id = " << p.emitter[k].id << '\n';
    s << "frequency_hz = " << Decimal(p.emitter[k].frequency_mhz, 3) << '\n';
    if (cdma) s << "kasami_index = " << p.emitter[k].kasami_index << '\n';
  }
  return s.str();
}

std::string ReceiverWordsText(const ReceiverParams& p) {
  char buf[512];  // 8 emitters of "emitter=65535:4294967.295:65535" and every key fit
  if (WriteReceiverWords(p, buf, sizeof buf) == 0) throw Error("config words", "longer than 512 characters");
  return buf;
}

ReceiverParams ParseReceiverWordsText(const std::string& words, const std::string& name) {
  ReceiverParams p;
  const char* error = nullptr;
  if (!ParseReceiverWords(words.c_str(), p, &error)) {
    // "config: unknown key" names no key: add the word.
    const char* at = words.c_str();
    Word w;
    while (NextWord(at, w)) {
      ReceiverParams scratch;
      const char* e = nullptr;
      if (ApplyReceiverWord(w, scratch, &e) == WordResult::kUnknownKey)
        throw Error(name, "unknown config word '" + std::string(w.key, w.key_len) + "'");
    }
    throw Error(name, error);
  }
  return p;
}

}  // namespace vlp::config
