// What `vlp report` reads: the fixes CSV (docs/fixes-csv.md, columns by name,
// today's form and the integrity form with empty pose fields alike), and
// optionally `vlp simulate`'s truth.csv (matched by window through
// locate::TruthPoses, as `vlp accuracy` matches) and an impact-row CSV
// (host/rows' reader). docs/report.md lists RequiredColumns().
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vlp::report {

// The fixes CSV's `status`, by kind.
enum class StatusKind { kOk, kExcluded, kInconsistent, kNoFix, kOther };
inline constexpr size_t kStatusKinds = 5;
// "ok", "excluded", "inconsistent", "no_fix", "other".
const char* StatusKindName(StatusKind kind);
// ok | excluded:ID[+ID] | inconsistent | no_fix; anything else (today's
// reason texts for a window without a fix) is kOther.
StatusKind ClassifyStatus(const std::string& status);

struct RequiredColumn {
  const char* input;  // "fixes", "truth", "impacts"
  std::string column;
  const char* use;    // what the report draws from it
};
// Every column the report needs, per input (the readers look these up).
const std::vector<RequiredColumn>& RequiredColumns();

struct FixPoint {
  long window = 0;
  std::string status;
  StatusKind kind = StatusKind::kOther;
  // x_mm, y_mm present and finite (empty fields, nan: no position).
  bool has_position = false;
  double x_mm = 0, y_mm = 0;
  // With truth: the window's true position, and the horizontal error of a
  // good fix (ok or excluded, with a position).
  bool has_truth = false;
  double true_x_mm = 0, true_y_mm = 0;
  size_t true_position = 0;  // TruePose::position
  bool has_error = false;
  double error_xy_mm = 0;
};
// A fix that counts as a position: ok or excluded, with a position.
inline bool IsGood(const FixPoint& f) {
  return f.has_position && (f.kind == StatusKind::kOk || f.kind == StatusKind::kExcluded);
}

struct SnrPoint {
  double t_s;
  double snr_db;
  bool flagged;  // flags != 0
};

struct ReportData {
  std::string fixes_path, truth_path, impacts_path;  // "" when not given
  std::vector<FixPoint> fixes;                       // in file order
  size_t status_counts[kStatusKinds] = {};
  std::map<std::string, size_t> other_statuses;      // the kOther texts and their counts
  size_t truth_positions = 0;
  size_t skipped_positions = 0;                     // min(skip_positions, truth_positions)
  std::map<uint16_t, std::vector<SnrPoint>> snr_by_emitter;  // impacts, in file order
};

// Reads the inputs (truth_csv / impacts_csv "" to leave them out). With
// truth, the windows of the first skip_positions true positions (those used
// for calibration, as `vlp accuracy --skip-positions`) get no error. Every
// problem is a vlp::Error naming the file: a missing column, a malformed
// number, an `ok` or `excluded` row without a position, no data rows, a
// window not in the truth.
ReportData ReadReportData(const std::string& fixes_csv, const std::string& truth_csv,
                          const std::string& impacts_csv, size_t skip_positions = 0);

// The horizontal errors of the good fixes, sorted ascending.
std::vector<double> SortedErrors(const ReportData& data);
// The q-quantile (0..1) of sorted values, linear between order statistics.
double Quantile(const std::vector<double>& sorted, double q);

}  // namespace vlp::report
