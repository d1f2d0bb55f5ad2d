#include "vlp/locate/accuracy.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/common/number_format.h"

namespace vlp::locate {
namespace {

struct TruePoseKey {
  double x, y, z, yaw;
  bool operator<(const TruePoseKey& o) const { return std::tie(x, y, z, yaw) < std::tie(o.x, o.y, o.z, o.yaw); }
};

class Accumulator {
 public:
  void Add(double v) {
    sum_ += v;
    sum_sq_ += v * v;
    max_ = std::max(max_, v);
    ++n_;
  }
  ErrorStats Stats() const {
    ErrorStats s;
    s.count = n_;
    if (n_ == 0) return s;
    s.mean = sum_ / n_;
    s.std = n_ > 1 ? std::sqrt(std::max(0.0, (sum_sq_ - n_ * s.mean * s.mean) / (n_ - 1))) : 0.0;
    s.max = max_;
    return s;
  }

 private:
  double sum_ = 0, sum_sq_ = 0, max_ = 0;
  size_t n_ = 0;
};

double WrapDegrees(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

}  // namespace

const std::vector<std::string>& TruthPoses::Columns() {
  static const std::vector<std::string> columns = {"window", "rx_x_mm", "rx_y_mm", "rx_z_mm", "rx_yaw_deg"};
  return columns;
}

TruthPoses TruthPoses::Read(const std::string& truth_csv) {
  const CsvTable truth = CsvTable::Read(truth_csv);
  const size_t tw = truth.Column(Columns()[0]), tx = truth.Column(Columns()[1]), ty = truth.Column(Columns()[2]),
               tz = truth.Column(Columns()[3]), tyaw = truth.Column(Columns()[4]);
  TruthPoses poses;
  poses.path_ = truth_csv;
  std::map<TruePoseKey, size_t> position_index;
  for (size_t r = 0; r < truth.num_rows(); ++r) {
    const long w = truth.Integer(r, tw);
    if (poses.pose_of_window_.count(w)) continue;
    const TruePoseKey p{truth.Number(r, tx), truth.Number(r, ty), truth.Number(r, tz), truth.Number(r, tyaw)};
    const auto it = position_index.emplace(p, position_index.size()).first;
    poses.pose_of_window_[w] = {p.x, p.y, p.z, p.yaw, it->second};
  }
  if (poses.pose_of_window_.empty()) throw Error(truth_csv, "no rows");
  poses.num_positions_ = position_index.size();
  return poses;
}

const TruePose& TruthPoses::OfWindow(long window, const std::string& fixes_csv) const {
  const auto it = pose_of_window_.find(window);
  if (it == pose_of_window_.end())
    throw Error(fixes_csv, "window " + std::to_string(window) + " is not in " + path_);
  return it->second;
}

AccuracyReport EvaluateFixes(const std::string& fixes_csv, const std::string& truth_csv,
                             size_t skip_positions) {
  const TruthPoses truth = TruthPoses::Read(truth_csv);
  const CsvTable fixes = CsvTable::Read(fixes_csv);
  const size_t fw = fixes.Column("window"), fx = fixes.Column("x_mm"), fy = fixes.Column("y_mm"),
               fz = fixes.Column("z_mm"), fyaw = fixes.Column("yaw_deg");
  AccuracyReport report;
  Accumulator xy, xyz, yaw;
  std::map<size_t, bool> positions_seen;
  for (size_t r = 0; r < fixes.num_rows(); ++r) {
    const TruePose& t = truth.OfWindow(fixes.Integer(r, fw), fixes_csv);
    const size_t position = t.position;
    if (position < skip_positions) continue;
    ++report.windows;
    positions_seen[position] = true;
    const double x = fixes.NumberAllowNan(r, fx), y = fixes.NumberAllowNan(r, fy),
                 z = fixes.NumberAllowNan(r, fz), yw = fixes.NumberAllowNan(r, fyaw);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++report.without_fix;
      continue;
    }
    const double dxy = std::hypot(x - t.x_mm, y - t.y_mm);
    xy.Add(dxy);
    xyz.Add(std::hypot(dxy, z - t.z_mm));
    if (std::isfinite(yw)) yaw.Add(std::fabs(WrapDegrees(yw - t.yaw_deg)));
  }
  if (report.windows == 0) throw Error(fixes_csv, "no window left to evaluate");
  report.xy_mm = xy.Stats();
  report.xyz_mm = xyz.Stats();
  report.yaw_deg = yaw.Stats();
  report.positions = positions_seen.size();
  report.skipped_positions = std::min(skip_positions, truth.num_positions());
  return report;
}

std::string FormatAccuracy(const AccuracyReport& r) {
  char buf[512];
  std::string s;
  std::snprintf(buf, sizeof buf, "positioning accuracy: %zu windows at %zu positions (%zu calibration positions left out), %zu without a fix\n",
                r.windows, r.positions, r.skipped_positions, r.without_fix);
  s += buf;
  s += "error            mean       std       max\n";
  auto row = [&](const char* name, const ErrorStats& e, const char* unit) {
    std::snprintf(buf, sizeof buf, "%-10s %9.3f %9.3f %9.3f  %s\n", name, e.mean, e.std, e.max, unit);
    s += buf;
  };
  row("xy", r.xy_mm, "mm");
  row("xyz", r.xyz_mm, "mm");
  row("|yaw|", r.yaw_deg, "deg");
  return WithoutNegativeZeros(s);
}

OutputTable AccuracyTable(const AccuracyReport& r) {
  OutputTable t({{"error", 0}, {"unit", 0}, {"mean", 3}, {"std", 3}, {"max", 3}, {"count", 0}});
  t.AddField("windows", static_cast<double>(r.windows), 0);
  t.AddField("positions", static_cast<double>(r.positions), 0);
  t.AddField("skipped_positions", static_cast<double>(r.skipped_positions), 0);
  t.AddField("without_fix", static_cast<double>(r.without_fix), 0);
  auto row = [&](const char* name, const ErrorStats& e, const char* unit) {
    t.AddRow({name, unit, e.mean, e.std, e.max, static_cast<double>(e.count)});
  };
  row("xy", r.xy_mm, "mm");
  row("xyz", r.xyz_mm, "mm");
  row("yaw", r.yaw_deg, "deg");
  return t;
}

}  // namespace vlp::locate
