// `vlp locate` as a library call: IMPACTS.csv + calib.toml -> fixes CSV.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/integrity.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {

struct WindowFix {
  uint32_t window = 0;
  double t_s = 0;  // window start (ImpactWindow::t_ns / 1e9)
  Fix fix;         // with its quality (integrity.h)
  std::vector<uint16_t> off_psd;  // emitters whose impact point was off the PSD (not used)
  Verdict verdict = Verdict::kNoFix;
  std::vector<uint16_t> excluded;  // emitters the chi^2 test excluded (integrity.h)
  std::string detail;              // the `detail` column

  // A position to use: ok or excluded (an inconsistent fix's pose is printed, flagged).
  bool located() const { return verdict == Verdict::kOk || verdict == Verdict::kExcluded; }
  // A pose to print: every verdict but no_fix.
  bool has_pose() const { return verdict != Verdict::kNoFix; }
};

// The `status` column: "ok"; "excluded:ID[+ID..]" for a fix without the
// off-PSD emitters or the ones the chi^2 test excluded (off-PSD first);
// "inconsistent"; "no_fix". The reason is in WindowFix::detail.
std::string FixStatus(const WindowFix& fix);
// "no valid emitter in this window", "inconsistent: chi2 ...": the reason a
// window is not located, for messages (the detail, its status first unless no_fix).
std::string WhyNotLocated(const WindowFix& fix);

ReceiverModel ModelFromCalibration(const calib::Calibration& calibration);

// One fix per window, tested (LocateChecked); rows with flags != 0 or emitters unknown
// to the calibration are not used (unknown ids are reported in `notes`), nor
// rows beyond options.max_incidence_rad (their emitters are noted too), nor
// rows off the PSD (options.psd_length_*_mm; in WindowFix::off_psd). Each
// impact's covariance is RowImpactCovariance's (window_samples of the
// window, options.window_taper_permille), else calibration.impact_sigma_mm.
std::vector<WindowFix> LocateWindows(const calib::Calibration& calibration,
                                     const std::vector<ImpactWindow>& windows, const LocateOptions& options,
                                     std::vector<std::string>* notes);

// The fixes CSV (docs/fixes-csv.md), written by `vlp locate` and, a line at a
// time, by `vlp live`: its columns, once, in order.
struct FixColumn {
  const char* name;
  const char* unit;
  const char* printf_format;                // of value(); nullptr: text()
  double (*value)(const WindowFix& fix);    // NaN: the field is empty
  const char* meaning;
  std::string (*text)(const WindowFix& fix) = nullptr;  // a text column (commas written as ';')
};
const std::vector<FixColumn>& FixColumns();

std::string FixesCsvHeader();                     // with its newline
std::string FixCsvLine(const WindowFix& fix);     // with its newline
void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes);

}  // namespace vlp::locate
