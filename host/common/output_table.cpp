#include "vlp/common/output_table.h"

#include <cmath>
#include <cstdio>

#include "vlp/common/error.h"
#include "vlp/common/number_format.h"

namespace vlp {
namespace {

// decimals < 0: 6 significant digits (%g), for values of any magnitude.
std::string Fixed(double v, int decimals) {
  char buffer[64];
  if (decimals < 0) std::snprintf(buffer, sizeof buffer, "%.6g", v);
  else std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return WithoutNegativeZeros(buffer);
}

}  // namespace

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", static_cast<unsigned>(c));
      out += u;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

CLI::Option* AddTableFormatOption(CLI::App* sub, TableFormat* format) {
  return sub
      ->add_option_function<std::string>(
          "--format",
          [format](const std::string& name) {
            *format = name == "csv" ? TableFormat::kCsv : name == "json" ? TableFormat::kJson : TableFormat::kText;
          },
          "text (a table for people), csv or json")
      ->check(CLI::IsMember({"text", "csv", "json"}))
      ->default_str("text");
}

void OutputTable::AddRow(std::vector<Value> row) {
  if (row.size() != columns_.size()) throw Error("OutputTable", "a row of " + std::to_string(row.size()) + " cells");
  rows_.push_back(std::move(row));
}

void OutputTable::AddField(const std::string& name, double value, int decimals) {
  fields_.emplace_back(name, std::isfinite(value) ? Fixed(value, decimals) : "null");
}

void OutputTable::WriteCsv(std::ostream& out) const {
  for (size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c].name;
  out << '\n';
  for (const auto& row : rows_) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (c) out << ',';
      const Value& v = row[c];
      if (v.is_text) out << CsvCell(v.text);
      else if (std::isfinite(v.number)) out << Fixed(v.number, columns_[c].decimals);
    }
    out << '\n';
  }
}

void OutputTable::WriteJson(std::ostream& out) const {
  out << "{";
  for (const auto& [name, text] : fields_) out << JsonString(name) << ": " << text << ", ";
  out << "\"rows\": [";
  for (size_t r = 0; r < rows_.size(); ++r) {
    out << (r ? ",\n  {" : "\n  {");
    for (size_t c = 0; c < columns_.size(); ++c) {
      const Value& v = rows_[r][c];
      out << (c ? ", " : "") << JsonString(columns_[c].name) << ": ";
      if (v.is_text) out << JsonString(v.text);
      else if (std::isfinite(v.number)) out << Fixed(v.number, columns_[c].decimals);
      else out << "null";
    }
    out << "}";
  }
  out << (rows_.empty() ? "]}\n" : "\n]}\n");
}

void OutputTable::Write(TableFormat format, std::ostream& out) const {
  if (format == TableFormat::kJson) WriteJson(out);
  else WriteCsv(out);
}

}  // namespace vlp
