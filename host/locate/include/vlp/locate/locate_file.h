// `vlp locate` as a library call: IMPACTS.csv + calib.toml -> fixes CSV.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {

struct WindowFix {
  uint32_t window;
  double t_s;  // window start (ImpactWindow::t_ns / 1e9)
  Fix fix;
  std::vector<uint16_t> off_psd;  // emitters whose impact point was off the PSD (not used)
};

// The `status` column: "ok"; "excluded:ID[+ID..]" for a fix without the
// off-PSD emitters; else why there is no fix (with the excluded ones).
std::string FixStatus(const WindowFix& fix);

ReceiverModel ModelFromCalibration(const calib::Calibration& calibration);

// One fix per window; rows with flags != 0 or emitters unknown
// to the calibration are not used (unknown ids are reported in `notes`), nor
// rows beyond options.max_incidence_rad (their emitters are noted too), nor
// rows off the PSD (options.psd_length_*_mm; in WindowFix::off_psd).
std::vector<WindowFix> LocateWindows(const calib::Calibration& calibration,
                                     const std::vector<ImpactWindow>& windows, const LocateOptions& options,
                                     std::vector<std::string>* notes);

// The fixes CSV (docs/fixes-csv.md), written by `vlp locate` and, a line at a
// time, by `vlp live`: its columns, once, in order.
struct FixColumn {
  const char* name;
  const char* unit;
  const char* printf_format;                // of value(); nullptr: the status text
  double (*value)(const WindowFix& fix);
  const char* meaning;
};
const std::vector<FixColumn>& FixColumns();

std::string FixesCsvHeader();                     // with its newline
std::string FixCsvLine(const WindowFix& fix);     // with its newline
void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes);

}  // namespace vlp::locate
