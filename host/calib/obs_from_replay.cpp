#include "vlp/calib/obs_from_replay.h"

#include <cmath>
#include <map>
#include <tuple>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::calib {

std::vector<CalibrationPosition> ObservationsFromReplay(const std::string& replay_csv, const std::string& truth_csv,
                                                        const ObsFromReplayOptions& options) {
  const CsvTable truth = CsvTable::Read(truth_csv);
  const size_t t_w = truth.Column("window"), t_x = truth.Column("rx_x_mm"), t_y = truth.Column("rx_y_mm"),
               t_z = truth.Column("rx_z_mm"), t_yaw = truth.Column("rx_yaw_deg");
  using PoseKey = std::tuple<double, double, double, double>;
  std::map<long, PoseKey> pose_of_window;
  for (size_t r = 0; r < truth.num_rows(); ++r) {
    const PoseKey key{truth.Number(r, t_x), truth.Number(r, t_y), truth.Number(r, t_z), truth.Number(r, t_yaw)};
    const long w = truth.Integer(r, t_w);
    auto [it, inserted] = pose_of_window.emplace(w, key);
    if (!inserted && it->second != key)
      throw Error(truth_csv, "window " + std::to_string(w) + " has rows with different receiver poses");
  }

  const std::vector<rows::ImpactRow> replay = rows::ReadImpactRows(replay_csv);
  struct Sum {
    double x = 0, y = 0;
    int n = 0;
  };
  std::map<PoseKey, std::map<std::string, Sum>> sums;
  std::vector<PoseKey> order;
  for (const rows::ImpactRow& row : replay) {
    const auto it = pose_of_window.find(row.window);
    if (it == pose_of_window.end())
      throw Error(replay_csv, "window " + std::to_string(row.window) + " is not in the truth file " + truth_csv);
    if (!sums.count(it->second)) order.push_back(it->second);
    auto& per_emitter = sums[it->second];
    if (row.flags != 0) continue;
    Sum& s = per_emitter[std::to_string(row.emitter)];
    s.x += row.x_nm / 1e6;  // the double nearest the printed mm, as strtod reads it
    s.y += row.y_nm / 1e6;
    ++s.n;
  }
  std::vector<CalibrationPosition> positions;
  for (const PoseKey& key : order) {
    CalibrationPosition p{"p" + std::to_string(positions.size()), std::get<0>(key), std::get<1>(key),
                          std::get<2>(key), std::get<3>(key), options.sigma_xy_mm, options.sigma_z_mm,
                          options.sigma_yaw_deg, {}};
    for (const auto& [emitter, s] : sums[key])
      if (s.n > 0) p.impacts.push_back({emitter, s.x / s.n, s.y / s.n});
    if (!p.impacts.empty()) positions.push_back(p);
    if (options.max_positions > 0 && static_cast<int>(positions.size()) == options.max_positions) break;
  }
  if (positions.empty()) throw Error(replay_csv, "no valid impact point (all rows flagged?)");
  return positions;
}

}  // namespace vlp::calib
