// `vlp calibrate OBS.csv --site site.toml --out calib.toml`
// `vlp calibrate --from-replay REPLAY.csv --truth TRUTH.csv --site site.toml --out calib.toml`
#include <chrono>
#include <cstdio>
#include <memory>

#include "vlp/calib/obs_from_replay.h"
#include "vlp/calib/weak_calibration.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/number_format.h"
#include "vlp/common/progress.h"
#include "vlp/geometry/angle_units.h"

namespace {

using vlp::geometry::kDegreesPerRadian;

struct CalibrateArgs {
  std::string obs, site, out, replay, truth, write_obs;
  vlp::calib::ObsFromReplayOptions from_replay;
};

void Run(const CalibrateArgs& a) {
  if (a.obs.empty() == a.replay.empty())
    throw vlp::Error("vlp calibrate", "give either OBS.csv or --from-replay REPLAY.csv --truth TRUTH.csv");
  if (!a.replay.empty() && a.truth.empty()) throw vlp::Error("vlp calibrate", "--from-replay needs --truth TRUTH.csv");
  std::vector<std::string> inputs{a.site};
  for (const std::string* in : {&a.obs, &a.replay, &a.truth})
    if (!in->empty()) inputs.push_back(*in);
  vlp::OutputFile out(a.out, inputs);
  std::unique_ptr<vlp::OutputFile> obs_out;
  if (!a.write_obs.empty()) obs_out = std::make_unique<vlp::OutputFile>(a.write_obs, inputs);
  const vlp::calib::Site site = vlp::calib::ReadSite(a.site);
  const std::string obs_name = a.obs.empty() ? a.replay : a.obs;
  const auto positions = a.obs.empty() ? vlp::calib::ObservationsFromReplay(a.replay, a.truth, a.from_replay)
                                       : vlp::calib::ReadObservations(a.obs);
  if (obs_out) {
    vlp::calib::WriteObservations(obs_out->stream(), positions);
    obs_out->Commit();
  }
  const auto t0 = std::chrono::steady_clock::now();
  vlp::Progress progress("calibrate", static_cast<size_t>(site.starts), "starts");
  const auto result = vlp::calib::CalibrateWeak(site, positions, obs_name,
                                                [&](int done) { progress.Update(static_cast<size_t>(done)); });
  progress.Finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vlp::calib::WriteCalibration(out.stream(), result.calibration);
  out.Commit();

  const auto& c = result.calibration;
  vlp::PrintNumbers("weak calibration: %zu positions, %d starts (best %d), %.1f ms\n", positions.size(),
              static_cast<int>(result.start_costs.size()), result.best_start, 1e3 * wall_s);
  vlp::PrintNumbers("  f   = %.5f +- %.5f mm\n", c.intrinsics.f_mm, c.sigma_f_mm);
  vlp::PrintNumbers("  Cx  = %.5f +- %.5f mm\n  Cy  = %.5f +- %.5f mm\n", c.intrinsics.cx_mm, c.sigma_cx_mm,
              c.intrinsics.cy_mm, c.sigma_cy_mm);
  vlp::PrintNumbers("  k1  = %.4e +- %.1e /mm^2   k2 = %.3e +- %.1e /mm^4\n", c.intrinsics.k1, c.sigma_k1,
              c.intrinsics.k2, c.sigma_k2);
  vlp::PrintNumbers("  alpha, beta, gamma = %.4f, %.4f, %.4f deg (+- %.4f, %.4f, %.4f)\n",
              c.misalignment.alpha_rad * kDegreesPerRadian, c.misalignment.beta_rad * kDegreesPerRadian,
              c.misalignment.gamma_rad * kDegreesPerRadian, c.sigma_alpha_deg, c.sigma_beta_deg, c.sigma_gamma_deg);
  for (const auto& e : c.emitters)
    vlp::PrintNumbers("  emitter %s = (%.2f, %.2f, %.2f) +- (%.2f, %.2f, %.2f) mm\n", e.id.c_str(), e.xyz_mm[0],
                e.xyz_mm[1], e.xyz_mm[2], e.sigma_mm[0], e.sigma_mm[1], e.sigma_mm[2]);
  vlp::PrintNumbers("  reprojection RMS = %.3f um, plane z = %.2f mm, scaled condition number %.3g\n",
              c.reprojection_rms_um, c.plane_z_mm, result.scaled_condition_number);
  for (const auto& w : c.warnings) std::fprintf(stderr, "vlp calibrate: warning: %s\n", w.c_str());
  std::printf("wrote %s\n", a.out.c_str());
  vlp::FlushStdout();
}

const vlp::CommandRegistrar kRegistrar("calibrate", [](CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* sub = app.add_subcommand(
      "calibrate",
      "Weak calibration (Ceres): lens f, Cx, Cy, k1 [k2], misalignment and emitter positions from\n"
      "impact points at a few receiver positions known to some sigma. Input either OBS.csv\n"
      "(position,emitter,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,sigma_xy_mm,sigma_z_mm,sigma_yaw_deg,x_mm,y_mm)\n"
      "or a simulation: --from-replay REPLAY.csv --truth TRUTH.csv (windows with the same true pose\n"
      "form one position; impacts averaged over valid windows; the true pose is the measurement,\n"
      "trusted to --positions-sigma-mm / --z-sigma-mm / --yaw-sigma-deg). See docs/geometry.md.");
  sub->add_option("obs", args->obs, "OBS.csv");
  sub->add_option("--site", args->site, "site.toml (emitters, PSD, lens nominal, bounds)")->required();
  sub->add_option("--out", args->out, "calib.toml to write")->required();
  sub->add_option("--from-replay", args->replay, "impact points from `vlp replay` (instead of OBS.csv)");
  sub->add_option("--truth", args->truth, "truth CSV from `vlp simulate` (with --from-replay)");
  sub->add_option("--positions-sigma-mm", args->from_replay.sigma_xy_mm, "sigma of receiver x, y (with --from-replay)")
      ->check(vlp::cli::Positive());
  sub->add_option("--z-sigma-mm", args->from_replay.sigma_z_mm, "sigma of receiver z (with --from-replay)")
      ->check(vlp::cli::Positive());
  sub->add_option("--yaw-sigma-deg", args->from_replay.sigma_yaw_deg, "sigma of receiver yaw (with --from-replay)")
      ->check(vlp::cli::Positive());
  sub->add_option("--max-positions", args->from_replay.max_positions,
                  "use only the first N distinct receiver poses (with --from-replay; 0 = all)")
      ->check(vlp::cli::Count());
  sub->add_option("--write-obs", args->write_obs, "also write the observations used as OBS.csv");
  sub->callback([args] { Run(*args); });
});

}  // namespace
