// Reading `vlp replay` output (IMPACTS.csv): one row per window per emitter,
// columns looked up by name (window, t_s, emitter, x_mm, y_mm, flags; others
// ignored). flags != 0 marks a row not to be trusted.
#pragma once

#include <string>
#include <vector>

namespace vlp::locate {

struct ImpactRow {
  long window;
  double t_s;
  std::string emitter;
  double x_mm;
  double y_mm;
  long flags;
};

struct ImpactWindow {
  long window;
  double t_s;
  std::vector<ImpactRow> rows;  // all rows of the window, valid or not
};

std::vector<ImpactRow> ReadImpacts(const std::string& path);
// Groups rows by window number, in order of first appearance.
std::vector<ImpactWindow> GroupByWindow(const std::vector<ImpactRow>& rows);

}  // namespace vlp::locate
