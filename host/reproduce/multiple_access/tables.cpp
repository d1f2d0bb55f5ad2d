#include "tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/input_file.h"
#include "vlp/common/output_file.h"

namespace vlp::reproduce::multiple_access {
namespace {
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

Table ReadTable(const std::string& path) {
  std::ifstream f = vlp::OpenInputFile(path);
  vlp::SkipUtf8Bom(f);
  Table t;
  std::string line;
  if (!std::getline(f, line)) throw vlp::Error(path, "empty file");
  t.header = Split(line);
  int row = 1;
  while (std::getline(f, line)) {
    ++row;
    if (line.empty()) continue;
    auto cells = Split(line);
    if (cells.size() != t.header.size()) throw vlp::Error(path, "row " + std::to_string(row) + ": wrong number of columns");
    t.keys.push_back(cells[0]);
    t.statistic.push_back(cells[1]);
    std::vector<double> v;
    for (size_t i = 2; i < cells.size(); ++i) {
      try {
        v.push_back(std::stod(cells[i]));
      } catch (...) {
        throw vlp::Error(path, "row " + std::to_string(row) + ": not a number '" + cells[i] + "'");
      }
    }
    t.values.push_back(v);
  }
  return t;
}

void WriteTable(const std::string& path, const Table& t, const std::vector<std::string>& inputs) {
  vlp::OutputFile out(path, inputs);
  std::ostream& f = out.stream();
  for (size_t i = 0; i < t.header.size(); ++i) f << (i ? "," : "") << t.header[i];
  f << '\n';
  for (size_t r = 0; r < t.keys.size(); ++r) {
    f << t.keys[r] << ',' << t.statistic[r];
    for (double v : t.values[r]) f << ',' << Format(v);
    f << '\n';
  }
  out.Commit();
}

Table MakeTable(const std::string& key_column, const std::vector<std::string>& snr_columns,
                const std::vector<std::string>& keys, const std::vector<std::vector<ErrorStats>>& cells) {
  Table t;
  t.header = {key_column, "statistic"};
  t.header.insert(t.header.end(), snr_columns.begin(), snr_columns.end());
  for (size_t k = 0; k < keys.size(); ++k) {
    for (const char* stat : {"mean", "std", "max"}) {
      t.keys.push_back(keys[k]);
      t.statistic.push_back(stat);
      std::vector<double> v;
      for (const auto& c : cells[k]) v.push_back(std::string(stat) == "mean" ? c.mean : std::string(stat) == "std" ? c.std : c.max);
      t.values.push_back(v);
    }
  }
  return t;
}

Comparison CompareMeans(const Table& ours, const Table& paper, double tolerance,
                        const std::vector<std::string>& skip_keys) {
  Comparison c;
  std::ostringstream md;
  md << "| " << paper.header[0];
  for (size_t i = 2; i < paper.header.size(); ++i) md << " | " << paper.header[i];
  md << " |\n|---";
  for (size_t i = 2; i < paper.header.size(); ++i) md << "|---";
  md << "|\n";
  std::vector<double> ratios;
  for (size_t r = 0; r < paper.keys.size(); ++r) {
    if (paper.statistic[r] != "mean") continue;
    size_t o = 0;
    while (o < ours.keys.size() && !(ours.keys[o] == paper.keys[r] && ours.statistic[o] == "mean")) ++o;
    if (o == ours.keys.size()) continue;
    const bool skip = std::find(skip_keys.begin(), skip_keys.end(), paper.keys[r]) != skip_keys.end();
    md << "| " << paper.keys[r] << (skip ? " (not counted)" : "");
    for (size_t i = 0; i < paper.values[r].size(); ++i) {
      const double ratio = ours.values[o][i] / paper.values[r][i];
      const bool ok = std::fabs(ratio - 1.0) <= tolerance;
      md << " | " << Format(ours.values[o][i]) << "/" << Format(paper.values[r][i]) << " = " << Format(ratio)
         << (ok ? "" : " **x**");
      if (skip) continue;
      ++c.cells;
      c.within += ok;
      ratios.push_back(ratio);
      c.min_ratio = std::min(c.min_ratio, ratio);
      c.max_ratio = std::max(c.max_ratio, ratio);
    }
    md << " |\n";
  }
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    c.median_ratio = ratios[ratios.size() / 2];
  }
  c.markdown = md.str();
  return c;
}

}  // namespace vlp::reproduce::multiple_access
