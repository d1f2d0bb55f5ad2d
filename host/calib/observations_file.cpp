#include "vlp/calib/observations_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/number_format.h"

namespace vlp::calib {

std::vector<CalibrationPosition> ReadObservations(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const size_t c_pos = t.Column("position"), c_em = t.Column("emitter"), c_x = t.Column("rx_x_mm"),
               c_y = t.Column("rx_y_mm"), c_z = t.Column("rx_z_mm"), c_yaw = t.Column("rx_yaw_deg"),
               c_sxy = t.Column("sigma_xy_mm"), c_sz = t.Column("sigma_z_mm"), c_syaw = t.Column("sigma_yaw_deg"),
               c_ix = t.Column("x_mm"), c_iy = t.Column("y_mm");
  std::vector<CalibrationPosition> positions;
  for (size_t r = 0; r < t.num_rows(); ++r) {
    CalibrationPosition p{t.Text(r, c_pos), t.Number(r, c_x), t.Number(r, c_y), t.Number(r, c_z),
                          t.Number(r, c_yaw), t.Number(r, c_sxy), t.Number(r, c_sz), t.Number(r, c_syaw), {}};
    if (p.sigma_xy_mm < 0 || p.sigma_z_mm < 0 || p.sigma_yaw_deg < 0)
      throw Error(path, "position '" + p.name + "': negative sigma");
    const PsdImpact impact{t.Text(r, c_em), t.Number(r, c_ix), t.Number(r, c_iy)};
    CalibrationPosition* existing = nullptr;
    for (auto& q : positions)
      if (q.name == p.name) existing = &q;
    if (existing == nullptr) {
      positions.push_back(p);
      existing = &positions.back();
    } else if (existing->x_mm != p.x_mm || existing->y_mm != p.y_mm || existing->z_mm != p.z_mm ||
               existing->yaw_deg != p.yaw_deg) {
      throw Error(path, "position '" + p.name + "' has rows with different receiver poses");
    }
    for (const auto& i : existing->impacts)
      if (i.emitter == impact.emitter)
        throw Error(path, "position '" + p.name + "', emitter '" + impact.emitter + "' appears twice");
    existing->impacts.push_back(impact);
  }
  if (positions.empty()) throw Error(path, "no observations");
  return positions;
}

void WriteObservations(const std::string& path, const std::vector<CalibrationPosition>& positions) {
  OutputFile out(path);
  WriteObservations(out.stream(), positions);
  out.Commit();
}

void WriteObservations(std::ostream& out, const std::vector<CalibrationPosition>& positions) {
  out << "position,emitter,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,sigma_xy_mm,sigma_z_mm,sigma_yaw_deg,x_mm,y_mm\n";
  char line[512];
  for (const auto& p : positions) {
    for (const auto& i : p.impacts) {
      std::snprintf(line, sizeof line, "%s,%s,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,%.9f,%.9f\n", p.name.c_str(),
                    i.emitter.c_str(), p.x_mm, p.y_mm, p.z_mm, p.yaw_deg, p.sigma_xy_mm, p.sigma_z_mm,
                    p.sigma_yaw_deg, i.x_mm, i.y_mm);
      out << WithoutNegativeZeros(line);
    }
  }
}

}  // namespace vlp::calib
