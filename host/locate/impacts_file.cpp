#include "vlp/locate/impacts_file.h"

#include <map>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"

namespace vlp::locate {

std::vector<ImpactRow> ReadImpacts(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  const size_t c_window = table.Column("window"), c_t = table.Column("t_s"),
               c_emitter = table.Column("emitter"), c_x = table.Column("x_mm"), c_y = table.Column("y_mm"),
               c_flags = table.Column("flags");
  std::vector<ImpactRow> rows;
  rows.reserve(table.num_rows());
  for (size_t r = 0; r < table.num_rows(); ++r) {
    ImpactRow row;
    row.window = table.Integer(r, c_window);
    row.t_s = table.NumberAllowNan(r, c_t);
    row.emitter = table.Text(r, c_emitter);
    row.x_mm = table.NumberAllowNan(r, c_x);  // NaN allowed: flagged or rejected later
    row.y_mm = table.NumberAllowNan(r, c_y);
    row.flags = table.Integer(r, c_flags);
    rows.push_back(row);
  }
  if (rows.empty()) throw Error(path, "no data rows");
  return rows;
}

std::vector<ImpactWindow> GroupByWindow(const std::vector<ImpactRow>& rows) {
  std::vector<ImpactWindow> windows;
  std::map<long, size_t> index;
  for (const auto& row : rows) {
    auto [it, inserted] = index.emplace(row.window, windows.size());
    if (inserted) windows.push_back({row.window, row.t_s, {}});
    windows[it->second].rows.push_back(row);
  }
  return windows;
}

}  // namespace vlp::locate
