// `vlp locate IMPACTS.csv --calib calib.toml [--height-mm H | --compute-height] [--yaw-deg Y]
//  [--psd-length-mm X,Y] [--frames frames.toml] [--out FILE]`
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "vlp/calib/calibration_file.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/locate/locate_file.h"
#include "vlp/locate/locate_flags.h"
#include "vlp/rows/impact_row_codec.h"

namespace {

struct LocateArgs {
  std::string impacts, calib, out;
  vlp::locate::LocateFlags flags;
};

void Run(const LocateArgs& a) {
  std::vector<std::string> inputs{a.impacts, a.calib};
  if (!a.flags.frames.empty()) inputs.push_back(a.flags.frames);
  vlp::OutputFile out(a.out, inputs);
  const vlp::calib::Calibration calibration = vlp::calib::ReadCalibration(a.calib);
  const std::optional<vlp::frames::FrameSetup> frames = vlp::locate::ReadFramesFlag(a.flags);
  const auto windows = vlp::locate::ReadImpactWindows(a.impacts);
  std::vector<std::string> notes;
  const vlp::locate::LocateOptions options = vlp::locate::ToLocateOptions(a.flags, calibration, &notes);
  auto fixes = vlp::locate::LocateWindows(calibration, windows, options, &notes);
  if (frames)
    for (auto& f : fixes) vlp::locate::ApplyOutputFrame(*frames, &f);
  for (const auto& n : notes) std::fprintf(stderr, "vlp locate: note: %s\n", n.c_str());
  size_t good = 0;
  const vlp::locate::WindowFix* first_bad = nullptr;
  for (const auto& f : fixes) {
    if (f.fix.ok) ++good;
    else if (first_bad == nullptr) first_bad = &f;
  }
  if (good == 0) {
    throw vlp::Error(a.impacts, "no window could be located (window " + std::to_string(first_bad->window) +
                                    ": " + first_bad->fix.error + ")");
  }
  vlp::locate::WriteFixesCsv(out.stream(), fixes);
  out.Commit();
  if (first_bad != nullptr) {
    std::fprintf(stderr, "vlp locate: %zu of %zu windows without a fix (first: window %" PRIu32 ": %s)\n",
                 fixes.size() - good, fixes.size(), first_bad->window, first_bad->fix.error.c_str());
  }
  vlp::FlushStdout();
}

const vlp::CommandRegistrar kRegistrar("locate", [](CLI::App& app) {
  auto args = std::make_shared<LocateArgs>();
  auto* sub = app.add_subcommand(
      "locate",
      "Position the receiver per window from `vlp replay` impact points.\n"
      "1 valid emitter: x,y (needs --yaw-deg; height known); 2: x,y,yaw (height known or\n"
      "--compute-height); >=3: full pose (or level with --level). Height defaults to plane_z_mm of calib.toml.\n"
      "Output columns: window,t_s,x_mm,y_mm,z_mm,yaw_deg,roll_deg,pitch_deg,emitters_used,\n"
      "residual_um,sigma_x_mm,sigma_y_mm,sigma_z_mm,sigma_yaw_deg,status");
  sub->add_option("impacts", args->impacts, "IMPACTS.csv written by `vlp replay` or `vlp decode` (docs/impact-rows.md)")->required();
  sub->add_option("--calib", args->calib, "calib.toml written by `vlp calibrate`")->required();
  vlp::locate::AddLocateFlags(sub, &args->flags);
  sub->add_option("--out", args->out, "output CSV (default: stdout)");
  sub->callback([args] { Run(*args); });
});

}  // namespace
