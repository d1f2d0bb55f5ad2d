// `vlp report` as a library call: the plots the inputs allow and the one
// self-contained HTML page (inline SVG and CSS; no script, nothing fetched).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vlp/report/plot.h"
#include "vlp/report/report_data.h"

namespace vlp::report {

// In page order: "track" (always), "error_cdf" and "error_map" (with truth),
// "snr" (with impacts), "status" (always). The plots draw from `data`: it
// must outlive them.
std::vector<Plot> ReportPlots(const ReportData& data);

// The page: the inputs, the status counts, the accuracy summary (with truth),
// each plot as an inline <svg> in a <figure class="plot" id="ID">, and what
// is left out for want of an input.
std::string ReportHtml(const ReportData& data, const std::vector<Plot>& plots);

struct ReportOptions {
  std::string fixes, truth, impacts;  // truth, impacts: "" to leave out
  std::string out;                    // report.html ("-": stdout)
  std::string png_dir;                // "": no PNGs; else ID.png for each plot, created if missing
  double png_scale = 2.0;             // PNG pixels per SVG unit
  size_t skip_positions = 0;
};

// Refuses an output that is an input and a bad --png-dir before any work;
// writes every file beside its target and renames it over it only when all
// are made (a failed run leaves an existing report and PNGs as they were).
// Returns the plots' ids written.
std::vector<std::string> WriteReport(const ReportOptions& options);

}  // namespace vlp::report
