#include "vlp/report/report_data.h"

#include <algorithm>
#include <cmath>

#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/locate/accuracy.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::report {
namespace {

constexpr const char* kFixesColumns[][2] = {
    {"window", "matching to the truth; order of the track"},
    {"x_mm", "track, error CDF, error map (empty or nan: no position)"},
    {"y_mm", "track, error CDF, error map (empty or nan: no position)"},
    {"status", "status counts; which positions count as fixes (ok, excluded:ID)"},
};
constexpr const char* kSnrColumn = "snr_db";

// x_mm/y_mm: empty (the integrity form) or nan is no position; garbage is an error.
bool ReadCoordinate(const CsvTable& t, size_t row, size_t column, double* value) {
  if (t.Text(row, column).empty()) return false;
  *value = t.NumberAllowNan(row, column);
  return std::isfinite(*value);
}

}  // namespace

const char* StatusKindName(StatusKind kind) {
  switch (kind) {
    case StatusKind::kOk: return "ok";
    case StatusKind::kExcluded: return "excluded";
    case StatusKind::kInconsistent: return "inconsistent";
    case StatusKind::kNoFix: return "no_fix";
    case StatusKind::kOther: break;
  }
  return "other";
}

StatusKind ClassifyStatus(const std::string& status) {
  if (status == "ok") return StatusKind::kOk;
  if (status.rfind("excluded:", 0) == 0 && status.size() > 9) return StatusKind::kExcluded;
  if (status == "inconsistent") return StatusKind::kInconsistent;
  if (status == "no_fix") return StatusKind::kNoFix;
  return StatusKind::kOther;
}

const std::vector<RequiredColumn>& RequiredColumns() {
  static const std::vector<RequiredColumn> columns = [] {
    std::vector<RequiredColumn> c;
    for (const auto& f : kFixesColumns) c.push_back({"fixes", f[0], f[1]});
    for (const std::string& name : locate::TruthPoses::Columns())
      c.push_back({"truth", name, "the true pose of each window, matched as `vlp accuracy` matches (error CDF, error map, truth on the track)"});
    for (const rows::Column& col : rows::Columns())
      if (col.required_to_read) c.push_back({"impacts", col.name, "read by the impact-row reader (docs/impact-rows.md)"});
    c.push_back({"impacts", kSnrColumn, "per-emitter SNR over time"});
    return c;
  }();
  return columns;
}

ReportData ReadReportData(const std::string& fixes_csv, const std::string& truth_csv,
                          const std::string& impacts_csv, size_t skip_positions) {
  ReportData data;
  data.fixes_path = fixes_csv;
  data.truth_path = truth_csv;
  data.impacts_path = impacts_csv;

  const CsvTable fixes = CsvTable::Read(fixes_csv);
  const size_t cw = fixes.Column(kFixesColumns[0][0]), cx = fixes.Column(kFixesColumns[1][0]),
               cy = fixes.Column(kFixesColumns[2][0]), cs = fixes.Column(kFixesColumns[3][0]);
  if (fixes.num_rows() == 0) throw Error(fixes_csv, "no data rows");
  for (size_t r = 0; r < fixes.num_rows(); ++r) {
    FixPoint f;
    f.window = fixes.Integer(r, cw);
    f.status = fixes.Text(r, cs);
    f.kind = ClassifyStatus(f.status);
    const bool has_x = ReadCoordinate(fixes, r, cx, &f.x_mm);
    const bool has_y = ReadCoordinate(fixes, r, cy, &f.y_mm);
    f.has_position = has_x && has_y;
    if (!f.has_position && (f.kind == StatusKind::kOk || f.kind == StatusKind::kExcluded)) {
      throw Error(fixes_csv, "line " + std::to_string(fixes.LineNumber(r)) + ": status '" + f.status +
                                 "' without a position (x_mm, y_mm empty or nan)");
    }
    ++data.status_counts[static_cast<size_t>(f.kind)];
    if (f.kind == StatusKind::kOther) ++data.other_statuses[f.status];
    data.fixes.push_back(std::move(f));
  }

  if (!truth_csv.empty()) {
    const locate::TruthPoses truth = locate::TruthPoses::Read(truth_csv);
    data.truth_positions = truth.num_positions();
    data.skipped_positions = std::min(skip_positions, truth.num_positions());
    for (FixPoint& f : data.fixes) {
      const locate::TruePose& t = truth.OfWindow(f.window, fixes_csv);
      f.has_truth = true;
      f.true_x_mm = t.x_mm;
      f.true_y_mm = t.y_mm;
      f.true_position = t.position;
      if (IsGood(f) && t.position >= skip_positions) {
        f.has_error = true;
        f.error_xy_mm = std::hypot(f.x_mm - t.x_mm, f.y_mm - t.y_mm);
      }
    }
  }

  if (!impacts_csv.empty()) {
    CsvTable::Read(impacts_csv).Column(kSnrColumn);  // the codec reads an absent column as 0
    for (const rows::ImpactRow& row : rows::ReadImpactRows(impacts_csv)) {
      data.snr_by_emitter[row.emitter].push_back(
          {static_cast<double>(row.t_ns) / 1e9, row.snr_cb / 100.0, row.flags != 0});
    }
  }
  return data;
}

std::vector<double> SortedErrors(const ReportData& data) {
  std::vector<double> e;
  for (const FixPoint& f : data.fixes)
    if (f.has_error) e.push_back(f.error_xy_mm);
  std::sort(e.begin(), e.end());
  return e;
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double at = q * static_cast<double>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

}  // namespace vlp::report
