#include "vlp/rows/impact_row_codec.h"

#include <limits>
#include <type_traits>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"

namespace vlp::rows {
namespace {

template <class T>
constexpr int64_t MinOf() { return static_cast<int64_t>(std::numeric_limits<T>::min()); }
template <class T>
constexpr int64_t MaxOf() {
  return std::numeric_limits<T>::max() > static_cast<uint64_t>(INT64_MAX) ? INT64_MAX
                                                                          : static_cast<int64_t>(std::numeric_limits<T>::max());
}

// A column of a scalar ImpactRow field.
template <auto Member>
Column Field(const char* name, unsigned set, TextForm form, int decimals, const char* unit, const char* field,
             const char* meaning, bool required = false) {
  using T = std::remove_reference_t<decltype(std::declval<ImpactRow&>().*Member)>;
  return {name, set, form, decimals, unit, field, meaning, required, MinOf<T>(), MaxOf<T>(),
          [](const ImpactRow& r) { return static_cast<int64_t>(r.*Member); },
          [](ImpactRow& r, int64_t v) { r.*Member = static_cast<T>(v); }};
}

// A column of one anode's amplitude.
template <size_t C>
Column ChannelAmplitude(const char* name, const char* field) {
  return {name, kChannelAmplitudeColumns, TextForm::kQ8, 8, "LSB", field,
          "amplitude of the emitter's tone on this anode (peak); replay only", false, 0, UINT32_MAX,
          [](const ImpactRow& r) { return static_cast<int64_t>(r.channel_amplitude_q8[C]); },
          [](ImpactRow& r, int64_t v) { r.channel_amplitude_q8[C] = static_cast<uint32_t>(v); }};
}

std::vector<Column> MakeColumns() {
  using R = ImpactRow;
  const TextForm kInt = TextForm::kInteger, kDec = TextForm::kDecimal, kQ8 = TextForm::kQ8;
  return {
      Field<&R::window>("window", kImpactColumns, kInt, 0, "", "window", "window number since the capture's start",
                        true),
      Field<&R::t_ns>("t_s", kImpactColumns, kDec, 9, "s", "t_ns (ns)",
                      "window start: first_sample / sample rate, rounded to 1 ns", true),
      Field<&R::emitter>("emitter", kImpactColumns, kInt, 0, "", "emitter (uint16)",
                         "emitter id, as in receiver.toml and calib.toml", true),
      Field<&R::frequency_mhz>("frequency_hz", kImpactColumns, kDec, 3, "Hz", "frequency_mhz (mHz)",
                               "the emitter's configured frequency"),
      Field<&R::x_nm>("x_mm", kImpactColumns, kDec, 6, "mm", "x_nm (nm)",
                      "impact point x, eqs. (1)-(2), origin at the PSD centre", true),
      Field<&R::y_nm>("y_mm", kImpactColumns, kDec, 6, "mm", "y_nm (nm)", "impact point y", true),
      Field<&R::amplitude_q8>("amplitude", kImpactColumns, kQ8, 8, "LSB", "amplitude_q8 (1/256 LSB)",
                              "peak of the four anodes' summed tone"),
      Field<&R::snr_cb>("snr_db", kImpactColumns, kDec, 2, "dB", "snr_cb (centi-dB)", "broadband SNR"),
      Field<&R::flags>("flags", kImpactColumns, kInt, 0, "", "flags (bits)",
                       "MeasurementFlag bits; not 0: the impact point is not used", true),
      Field<&R::first_sample>("first_sample", kImpactColumns, kInt, 0, "samples", "first_sample",
                              "the window's first sample, window x window_samples"),
      Field<&R::clipped_samples>("clipped_samples", kImpactColumns, kInt, 0, "channel-samples", "clipped_samples",
                                 "channel-samples of the window at an ADC rail"),
      Field<&R::missing_samples>("missing_samples", kImpactColumns, kInt, 0, "samples", "missing_samples",
                                 "samples of the window lost to a DMA overrun (0 in a replay)"),
      Field<&R::overruns_total>("overruns_total", kImpactColumns, kInt, 0, "ring blocks", "overruns_total",
                                "ring blocks lost since the start (0 in a replay)"),
      ChannelAmplitude<0>("amplitude_x1", "channel_amplitude_q8[0] (1/256 LSB)"),
      ChannelAmplitude<1>("amplitude_x2", "channel_amplitude_q8[1] (1/256 LSB)"),
      ChannelAmplitude<2>("amplitude_y1", "channel_amplitude_q8[2] (1/256 LSB)"),
      ChannelAmplitude<3>("amplitude_y2", "channel_amplitude_q8[3] (1/256 LSB)"),
      Field<&R::dropped_frames>("dropped_frames", kLinkColumns, kInt, 0, "frames", "dropped_frames",
                                "frames the firmware could not send since the start; decode/live only"),
  };
}

constexpr int64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};

std::string FixedText(int64_t value, int decimals, int64_t unit_denominator, int64_t scale) {
  // value / unit_denominator printed with `decimals` digits, where
  // scale = 10^decimals / unit_denominator exactly (1 for kDecimal).
  const bool negative = value < 0;
  const uint64_t a = negative ? 0 - static_cast<uint64_t>(value) : static_cast<uint64_t>(value);
  const uint64_t whole = a / static_cast<uint64_t>(unit_denominator);
  const uint64_t frac = (a % static_cast<uint64_t>(unit_denominator)) * static_cast<uint64_t>(scale);
  std::string digits = std::to_string(frac);
  std::string text = (negative ? "-" : "") + std::to_string(whole) + "." +
                     std::string(static_cast<size_t>(decimals) - digits.size(), '0') + digits;
  return text;
}

}  // namespace

uint64_t WindowStartNs(uint64_t first_sample, double sample_rate_hz) {
  constexpr uint64_t kNsPerS = 1000000000;
  if (sample_rate_hz >= 1 && sample_rate_hz <= 4294967295.0 &&
      sample_rate_hz == static_cast<double>(static_cast<uint64_t>(sample_rate_hz))) {
    const uint64_t fs = static_cast<uint64_t>(sample_rate_hz);
    const uint64_t whole = first_sample / fs, rest = first_sample % fs;  // rest * 1e9 < 2^63
    return whole * kNsPerS + (rest * kNsPerS + fs / 2) / fs;
  }
  return static_cast<uint64_t>(static_cast<double>(first_sample) / sample_rate_hz * 1e9 + 0.5);
}

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = MakeColumns();
  return columns;
}

std::string FormatField(const Column& c, const ImpactRow& row) {
  const int64_t v = c.get(row);
  switch (c.form) {
    case TextForm::kInteger: return std::to_string(v);
    case TextForm::kDecimal:
      if (c.decimals == 0) return std::to_string(v);
      return FixedText(v, c.decimals, kPow10[c.decimals], 1);
    case TextForm::kQ8: return FixedText(v, 8, 256, 390625);  // 1/256 = 390625e-8
  }
  return {};
}

std::string CsvHeader(unsigned sets) {
  std::string header;
  for (const Column& c : Columns()) {
    if ((c.set & sets) == 0) continue;
    if (!header.empty()) header += ',';
    header += c.name;
  }
  return header;
}

ImpactRowWriter::ImpactRowWriter(std::ostream& out, Format format, unsigned sets) : out_(out), format_(format) {
  for (const Column& c : Columns())
    if ((c.set & sets) != 0) columns_.push_back(&c);
}

void ImpactRowWriter::Header() {
  if (format_ != Format::kCsv) return;
  std::string line;
  for (const Column* c : columns_) line += (line.empty() ? "" : ",") + std::string(c->name);
  out_ << line << '\n';
}

void ImpactRowWriter::Write(const ImpactRow& row) {
  std::string line = format_ == Format::kJsonl ? "{" : "";
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line += ',';
    if (format_ == Format::kJsonl) line += '"' + std::string(columns_[i]->name) + "\":";
    line += FormatField(*columns_[i], row);
  }
  line += format_ == Format::kJsonl ? "}\n" : "\n";
  out_ << line;
}

bool ParseField(const Column& c, const std::string& text, int64_t* value, std::string* why) {
  const int decimals = c.form == TextForm::kInteger ? 0 : c.form == TextForm::kQ8 ? 8 : c.decimals;
  size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (negative) ++i;
  unsigned __int128 whole = 0, frac = 0;
  size_t whole_digits = 0, frac_digits = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++whole_digits)
    if (whole_digits < 30) whole = whole * 10 + static_cast<unsigned>(text[i] - '0');
  bool point = false;
  if (i < text.size() && text[i] == '.') {
    point = true;
    for (++i; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++frac_digits)
      if (frac_digits < 30) frac = frac * 10 + static_cast<unsigned>(text[i] - '0');
  }
  const char* form = c.form == TextForm::kInteger ? "an integer" : "a decimal number";
  if (i != text.size() || whole_digits == 0 || (point && frac_digits == 0) || (point && decimals == 0)) {
    *why = "not " + std::string(form) + ": '" + text + "'";
    return false;
  }
  if (static_cast<int>(frac_digits) > decimals) {
    *why = "more than " + std::to_string(decimals) + " decimals: '" + text + "'";
    return false;
  }
  if (whole_digits > 20) {
    *why = "out of range: '" + text + "'";
    return false;
  }
  for (size_t d = frac_digits; d < static_cast<size_t>(decimals); ++d) frac *= 10;
  unsigned __int128 magnitude = whole * kPow10[decimals] + frac;  // in units of 10^-decimals
  if (c.form == TextForm::kQ8) {
    if ((magnitude * 256) % kPow10[8] != 0) {
      *why = "not a multiple of 1/256: '" + text + "'";
      return false;
    }
    magnitude = magnitude * 256 / kPow10[8];
  }
  const __int128 v = negative ? -static_cast<__int128>(magnitude) : static_cast<__int128>(magnitude);
  if (magnitude > static_cast<unsigned __int128>(INT64_MAX) || v < c.min || v > c.max) {
    *why = "out of range: '" + text + "'";
    return false;
  }
  *value = static_cast<int64_t>(v);
  return true;
}

std::vector<ImpactRow> ReadImpactRows(const std::string& path, std::vector<size_t>* line_numbers) {
  const CsvTable table = CsvTable::Read(path);
  struct Present {
    const Column* column;
    size_t index;
  };
  std::vector<Present> present;
  for (const Column& c : Columns()) {
    if (c.required_to_read) present.push_back({&c, table.Column(c.name)});  // throws naming the column
    else if (table.HasColumn(c.name)) present.push_back({&c, table.Column(c.name)});
  }
  std::vector<ImpactRow> rows;
  rows.reserve(table.num_rows());
  for (size_t r = 0; r < table.num_rows(); ++r) {
    ImpactRow row;
    for (const Present& p : present) {
      int64_t value = 0;
      std::string why;
      if (!ParseField(*p.column, table.Text(r, p.index), &value, &why))
        throw Error(path, "line " + std::to_string(table.LineNumber(r)) + ", column '" + p.column->name + "': " + why);
      p.column->put(row, value);
    }
    rows.push_back(row);
    if (line_numbers != nullptr) line_numbers->push_back(table.LineNumber(r));
  }
  if (rows.empty()) throw Error(path, "no data rows");
  return rows;
}

}  // namespace vlp::rows
