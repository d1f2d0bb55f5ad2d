// A small CSV reader for the toolkit's own files (header line, comma
// separated, no quoting). Columns are looked up by name; every failure is a
// vlp::Error naming the file, the line and the column.
#pragma once

#include <string>
#include <vector>

namespace vlp {

class CsvTable {
 public:
  static CsvTable Read(const std::string& path);

  const std::string& path() const { return path_; }
  size_t num_rows() const { return rows_.size(); }
  size_t num_columns() const { return header_.size(); }
  bool HasColumn(const std::string& name) const;
  // Index of a required column; throws "PATH: missing column 'NAME'".
  size_t Column(const std::string& name) const;
  const std::string& Text(size_t row, size_t column) const { return rows_[row][column]; }
  // Parses a number; NaN or garbage is an error naming line and column.
  double Number(size_t row, size_t column) const;
  double NumberAllowNan(size_t row, size_t column) const;
  long Integer(size_t row, size_t column) const;
  // The file's line number of a data row (for a caller's own messages).
  size_t LineNumber(size_t row) const { return line_numbers_[row]; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<size_t> line_numbers_;
};

}  // namespace vlp
