#include "vlp/live/impact_rows.h"

#include <cstdlib>
#include <sstream>
#include <string>

namespace vlp::live {
namespace {

// The replay CSV's own text of the row, parsed the way CsvTable parses it
// (strtod): t_s is printed with 9 decimals and x, y with 6, and the fixes
// must see exactly those values.
locate::ImpactRow ParseFormattedRow(const decode::ReplayRow& row) {
  std::istringstream line(decode::FormatReplayRow(row));
  std::string field[9];
  for (std::string& f : field) std::getline(line, f, ',');
  locate::ImpactRow impact;
  impact.window = std::strtol(field[0].c_str(), nullptr, 10);
  impact.t_s = std::strtod(field[1].c_str(), nullptr);
  impact.emitter = field[2];
  impact.x_mm = std::strtod(field[4].c_str(), nullptr);
  impact.y_mm = std::strtod(field[5].c_str(), nullptr);
  impact.flags = std::strtol(field[8].c_str(), nullptr, 10);
  return impact;
}

}  // namespace

locate::ImpactWindow ToImpactWindow(uint32_t window, double t_s, const std::vector<decode::ReplayRow>& rows) {
  locate::ImpactWindow w{static_cast<long>(window), t_s, {}};
  for (const decode::ReplayRow& row : rows) w.rows.push_back(ParseFormattedRow(row));
  if (!w.rows.empty()) w.t_s = w.rows.front().t_s;
  return w;
}

}  // namespace vlp::live
