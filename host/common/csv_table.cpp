#include "vlp/common/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/input_file.h"

namespace vlp {
namespace {

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    fields.push_back(b == std::string::npos ? std::string() : field.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in = OpenInputFile(path);
  SkipUtf8Bom(in);
  CsvTable table;
  table.path_ = path;
  std::string line;
  size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (table.header_.empty()) {
      table.header_ = SplitLine(line);
      continue;
    }
    auto fields = SplitLine(line);
    if (fields.size() != table.header_.size()) {
      throw Error(path, "line " + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                            " fields, header has " + std::to_string(table.header_.size()) +
                            " (truncated or wrong-format file?)");
    }
    table.rows_.push_back(std::move(fields));
    table.line_numbers_.push_back(line_number);
  }
  if (table.header_.empty()) throw Error(path, "empty file (no CSV header)");
  return table;
}

bool CsvTable::HasColumn(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

size_t CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw Error(path_, "missing column '" + name + "'");
}

double CsvTable::NumberAllowNan(size_t row, size_t column) const {
  const std::string& text = rows_[row][column];
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE) {
    throw Error(path_, "line " + std::to_string(line_numbers_[row]) + ", column '" + header_[column] +
                           "': not a number: '" + text + "'");
  }
  return value;
}

double CsvTable::Number(size_t row, size_t column) const {
  const double value = NumberAllowNan(row, column);
  if (!std::isfinite(value)) {
    throw Error(path_, "line " + std::to_string(line_numbers_[row]) + ", column '" + header_[column] +
                           "': value is not finite: '" + rows_[row][column] + "'");
  }
  return value;
}

long CsvTable::Integer(size_t row, size_t column) const {
  const double value = Number(row, column);
  if (value != std::floor(value)) {
    throw Error(path_, "line " + std::to_string(line_numbers_[row]) + ", column '" + header_[column] +
                           "': not an integer: '" + rows_[row][column] + "'");
  }
  // Doubles hold every integer up to 2^53 exactly; beyond is no index or count of ours.
  if (!(std::fabs(value) <= 9007199254740992.0)) {
    throw Error(path_, "line " + std::to_string(line_numbers_[row]) + ", column '" + header_[column] +
                           "': integer out of range: '" + rows_[row][column] + "'");
  }
  return static_cast<long>(value);
}

}  // namespace vlp
