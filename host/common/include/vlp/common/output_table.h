// A small result table written as CSV or JSON (`--format csv|json` of the
// commands whose default output is a human-readable table: boundaries,
// accuracy). Numbers print with the column's fixed decimals and never as
// negative zero; NaN is an empty CSV cell and JSON null.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace vlp {

// A JSON string literal of s (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& s);

enum class TableFormat { kText, kCsv, kJson };

// --format text|csv|json on sub (default text), stored in *format.
CLI::Option* AddTableFormatOption(CLI::App* sub, TableFormat* format);

class OutputTable {
 public:
  struct Column {
    std::string name;
    int decimals;  // of a number (< 0: 6 significant digits)
  };
  struct Value {
    Value(double v) : number(v) {}  // NOLINT: cells are written inline
    Value(std::string t) : text(std::move(t)), is_text(true) {}  // NOLINT
    Value(const char* t) : text(t), is_text(true) {}            // NOLINT
    double number = 0;
    std::string text;
    bool is_text = false;
  };

  explicit OutputTable(std::vector<Column> columns) : columns_(std::move(columns)) {}
  void AddRow(std::vector<Value> row);
  // A value about the whole table: a top-level JSON member (not in the CSV).
  void AddField(const std::string& name, double value, int decimals);

  // Header line and one line per row.
  void WriteCsv(std::ostream& out) const;
  // {"field": ..., "rows": [{"column": value, ...}, ...]}
  void WriteJson(std::ostream& out) const;
  void Write(TableFormat format, std::ostream& out) const;  // csv or json

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<Value>> rows_;
  std::vector<std::pair<std::string, std::string>> fields_;  // name, JSON text
};

}  // namespace vlp
