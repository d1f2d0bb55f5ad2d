#include "vlp/locate/impacts_file.h"

#include <cstdint>
#include <map>
#include <utility>

#include "vlp/common/error.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::locate {

std::vector<ImpactWindow> GroupByWindow(const std::vector<rows::ImpactRow>& rows) {
  std::vector<ImpactWindow> windows;
  std::map<uint32_t, size_t> index;
  for (const auto& row : rows) {
    auto [it, inserted] = index.emplace(row.window, windows.size());
    if (inserted) windows.push_back({row.window, row.t_ns, {}});
    windows[it->second].rows.push_back(row);
  }
  uint32_t samples = 0;
  for (const auto& row : rows) {
    if (row.window > 0 && row.first_sample > 0 && row.first_sample % row.window == 0 &&
        row.first_sample / row.window <= UINT32_MAX) {
      samples = static_cast<uint32_t>(row.first_sample / row.window);
      break;
    }
  }
  for (auto& w : windows) w.window_samples = samples;
  return windows;
}

size_t FindRepeatedRow(const std::vector<rows::ImpactRow>& rows, size_t* first) {
  std::map<std::pair<uint32_t, uint16_t>, size_t> seen;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto [it, inserted] = seen.emplace(std::make_pair(rows[i].window, rows[i].emitter), i);
    if (!inserted) {
      *first = it->second;
      return i;
    }
  }
  return rows.size();
}

std::vector<ImpactWindow> ReadImpactWindows(const std::string& path) {
  std::vector<size_t> lines;
  const std::vector<rows::ImpactRow> rows = rows::ReadImpactRows(path, &lines);
  size_t first = 0;
  const size_t repeated = FindRepeatedRow(rows, &first);
  if (repeated < rows.size()) {
    throw Error(path, "line " + std::to_string(lines[repeated]) + ": window " + std::to_string(rows[repeated].window) +
                          ", emitter " + std::to_string(rows[repeated].emitter) + " repeats line " +
                          std::to_string(lines[first]) + " (one row per window and emitter)");
  }
  return GroupByWindow(rows);
}

}  // namespace vlp::locate
