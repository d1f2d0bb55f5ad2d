// `vlp accuracy FIXES.csv --truth TRUTH.csv [--skip-positions N]`
#include <cstdio>
#include <memory>

#include "vlp/common/command_registry.h"
#include "vlp/locate/accuracy.h"

namespace {

struct AccuracyArgs {
  std::string fixes, truth;
  size_t skip_positions = 0;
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
                  "leave out the first N true positions (those used for calibration)");
  sub->callback([args] {
    const auto report = vlp::locate::EvaluateFixes(args->fixes, args->truth, args->skip_positions);
    std::fputs(vlp::locate::FormatAccuracy(report).c_str(), stdout);
  });
});

}  // namespace
