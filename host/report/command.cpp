// `vlp report FIXES.csv [--truth truth.csv] [--impacts impacts.csv] --out report.html [--png-dir DIR]`
#include <memory>

#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/output_file.h"
#include "vlp/report/report.h"

namespace {

const vlp::CommandRegistrar kRegistrar("report", [](CLI::App& app) {
  auto args = std::make_shared<vlp::report::ReportOptions>();
  auto* sub = app.add_subcommand(
      "report",
      "One self-contained HTML page of a run (docs/report.md): the track (and the truth), the error CDF\n"
      "and the error map over the floor (with --truth), per-emitter SNR over time (with --impacts) and\n"
      "the status counts; plots as inline SVG, and as PNG with --png-dir");
  sub->add_option("fixes", args->fixes, "fixes CSV written by `vlp locate` or `vlp live` (docs/fixes-csv.md)")->required();
  sub->add_option("--truth", args->truth, "truth.csv written by `vlp simulate`");
  sub->add_option("--impacts", args->impacts, "impact rows CSV of the run (docs/impact-rows.md)");
  sub->add_option("--out", args->out, "the report (HTML)")->required();
  sub->add_option("--png-dir", args->png_dir, "also write each plot as DIR/ID.png (created if missing)");
  sub->add_option("--png-scale", args->png_scale, "PNG pixels per SVG point")
      ->check(vlp::cli::InRange(0.25, 8))
      ->capture_default_str();
  sub->add_option("--skip-positions", args->skip_positions,
                  "with --truth: leave the first N true positions (those used for calibration) out of the errors")
      ->check(vlp::cli::Count());
  sub->callback([args] {
    vlp::report::WriteReport(*args);
    vlp::FlushStdout();
  });
});

}  // namespace
