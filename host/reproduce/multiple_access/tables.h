// CSV tables in the layout of data/reference/seed000_*.csv (the paper's tables) and the
// cell-by-cell comparison (ours / paper) written into the markdown summary.
#pragma once

#include <string>
#include <vector>

#include "experiments.h"

namespace vlp::reproduce::multiple_access {

struct Table {
  std::vector<std::string> header;               // first two: row key, statistic
  std::vector<std::string> keys;                 // per row
  std::vector<std::string> statistic;            // per row: mean, std, max
  std::vector<std::vector<double>> values;       // per row
};

Table ReadTable(const std::string& path);  // throws vlp::Error(path, ...)
// `inputs`: what the run reads (vlp::OutputFile refuses to write over one).
void WriteTable(const std::string& path, const Table& t, const std::vector<std::string>& inputs = {});

// rows: for each key, mean/std/max rows.
Table MakeTable(const std::string& key_column, const std::vector<std::string>& snr_columns,
                const std::vector<std::string>& keys, const std::vector<std::vector<ErrorStats>>& cells);

struct Comparison {
  int cells = 0, within = 0;  // mean cells, and those within the tolerance
  double min_ratio = 1e300, max_ratio = 0.0, median_ratio = 0.0;
  std::string markdown;        // ratio table of the mean cells
};

// Compares the mean rows of `ours` with `paper` (same layout). Rows whose key
// is in `skip_keys` are shown but not counted.
Comparison CompareMeans(const Table& ours, const Table& paper, double tolerance,
                        const std::vector<std::string>& skip_keys = {});

}  // namespace vlp::reproduce::multiple_access
