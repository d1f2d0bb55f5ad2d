// `vlp accuracy FIXES.csv --truth TRUTH.csv [--skip-positions N] [--format text|csv|json]`
#include <cstdio>
#include <iostream>
#include <memory>

#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/output_file.h"
#include "vlp/locate/accuracy.h"

namespace {

struct AccuracyArgs {
  std::string fixes, truth;
  size_t skip_positions = 0;
  vlp::TableFormat format = vlp::TableFormat::kText;
};

const vlp::CommandRegistrar kRegistrar("accuracy", [](CLI::App& app) {
  auto args = std::make_shared<AccuracyArgs>();
  auto* sub = app.add_subcommand(
      "accuracy",
      "Positioning error of `vlp locate` fixes against `vlp simulate`'s truth.csv:\n"
      "mean, std and max of the xy, xyz and yaw errors (like Table 2 of the weak-calibration paper)");
  sub->add_option("fixes", args->fixes, "fixes CSV written by `vlp locate`")->required();
  sub->add_option("--truth", args->truth, "truth.csv written by `vlp simulate`")->required();
  sub->add_option("--skip-positions", args->skip_positions,
                  "leave out the first N true positions (those used for calibration)")
      ->check(vlp::cli::Count());
  vlp::AddTableFormatOption(sub, &args->format);
  sub->callback([args] {
    const auto report = vlp::locate::EvaluateFixes(args->fixes, args->truth, args->skip_positions);
    if (args->format == vlp::TableFormat::kText) std::fputs(vlp::locate::FormatAccuracy(report).c_str(), stdout);
    else vlp::locate::AccuracyTable(report).Write(args->format, std::cout);
    vlp::FlushStdout();
  });
});

}  // namespace
