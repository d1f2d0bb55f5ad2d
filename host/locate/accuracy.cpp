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

constexpr size_t kNoColumn = static_cast<size_t>(-1);

struct TruePose {
  double x, y, z, yaw;
  bool operator<(const TruePose& o) const { return std::tie(x, y, z, yaw) < std::tie(o.x, o.y, o.z, o.yaw); }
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

AccuracyReport EvaluateFixes(const std::string& fixes_csv, const std::string& truth_csv,
                             size_t skip_positions) {
  const CsvTable truth = CsvTable::Read(truth_csv);
  const size_t tw = truth.Column("window"), tx = truth.Column("rx_x_mm"), ty = truth.Column("rx_y_mm"),
               tz = truth.Column("rx_z_mm"), tyaw = truth.Column("rx_yaw_deg");
  // One true pose per window (truth has a row per window and emitter); poses
  // numbered in order of first appearance.
  std::map<long, TruePose> pose_of_window;
  std::map<TruePose, size_t> position_index;
  std::map<long, size_t> position_of_window;
  for (size_t r = 0; r < truth.num_rows(); ++r) {
    const long w = truth.Integer(r, tw);
    if (pose_of_window.count(w)) continue;
    const TruePose p{truth.Number(r, tx), truth.Number(r, ty), truth.Number(r, tz), truth.Number(r, tyaw)};
    pose_of_window[w] = p;
    const auto it = position_index.emplace(p, position_index.size()).first;
    position_of_window[w] = it->second;
  }
  if (pose_of_window.empty()) throw Error(truth_csv, "no rows");

  const CsvTable fixes = CsvTable::Read(fixes_csv);
  const size_t fw = fixes.Column("window"), fx = fixes.Column("x_mm"), fy = fixes.Column("y_mm"),
               fz = fixes.Column("z_mm"), fyaw = fixes.Column("yaw_deg");
  const size_t fs = fixes.HasColumn("status") ? fixes.Column("status") : kNoColumn;
  AccuracyReport report;
  Accumulator xy, xyz, yaw;
  std::map<size_t, bool> positions_seen;
  for (size_t r = 0; r < fixes.num_rows(); ++r) {
    const long w = fixes.Integer(r, fw);
    const auto it = pose_of_window.find(w);
    if (it == pose_of_window.end()) throw Error(fixes_csv, "window " + std::to_string(w) + " is not in " + truth_csv);
    const size_t position = position_of_window[w];
    if (position < skip_positions) continue;
    ++report.windows;
    positions_seen[position] = true;
    // A window without a fix: empty pose fields (or nan, before the
    // integrity statuses), or a status other than ok / excluded:ID.
    const auto value = [&](size_t c) { return fixes.Text(r, c).empty() ? NAN : fixes.NumberAllowNan(r, c); };
    const double x = value(fx), y = value(fy), z = value(fz), yw = value(fyaw);
    const bool flagged = fs != kNoColumn && fixes.Text(r, fs) != "ok" && fixes.Text(r, fs).rfind("excluded:", 0) != 0;
    if (flagged || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++report.without_fix;
      continue;
    }
    const TruePose& t = it->second;
    const double dxy = std::hypot(x - t.x, y - t.y);
    xy.Add(dxy);
    xyz.Add(std::hypot(dxy, z - t.z));
    if (std::isfinite(yw)) yaw.Add(std::fabs(WrapDegrees(yw - t.yaw)));
  }
  if (report.windows == 0) throw Error(fixes_csv, "no window left to evaluate");
  report.xy_mm = xy.Stats();
  report.xyz_mm = xyz.Stats();
  report.yaw_deg = yaw.Stats();
  report.positions = positions_seen.size();
  report.skipped_positions = std::min(skip_positions, position_index.size());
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
