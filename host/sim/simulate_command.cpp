// `vlp simulate SCENARIO.toml --out-dir DIR [--true-calib FILE]`: capture.wav
// (X1 X2 Y1 Y2, 16-bit PCM), truth.csv and receiver.toml (for `vlp replay`);
// optionally the scenario's true calibration as a calib.toml (for `vlp locate`).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "vlp/calib/calibration_file.h"
#include "vlp/capture/wav_writer.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/progress.h"
#include "vlp/sim/simulator.h"

namespace {

struct SimulateOptions {
  std::string scenario;
  std::string out_dir;
  std::string true_calib;
};

// What a perfect calibration of the scenario would give (docs/calib-toml.md):
// its lens and misalignment, its emitters (dark ones too: they are
// configured) with their beams' half-power angles, the mean lens height of
// its windows, its PSD and its wall (its true reflectance, as exact); no sigma.
vlp::calib::Calibration TrueCalibration(const vlp::sim::Scenario& s) {
  vlp::calib::Calibration c;
  c.intrinsics = s.receiver.intrinsics;
  c.misalignment = s.receiver.misalignment;
  for (const auto& e : s.emitters) {
    vlp::calib::EmitterPosition p{std::to_string(e.id), {e.position_mm[0], e.position_mm[1], e.position_mm[2]}};
    p.half_power_angle_deg = e.half_power_angle_deg;
    c.emitters.push_back(p);
  }
  if (s.wall) c.walls.push_back(*s.wall);
  const auto poses = vlp::sim::WindowPoses(s);
  double z = 0.0;
  for (const auto& p : poses) z += p.z_mm;
  c.plane_z_mm = poses.empty() ? 0.0 : z / static_cast<double>(poses.size());
  c.psd_length_x_mm = s.receiver.psd_length_x_mm;
  c.psd_length_y_mm = s.receiver.psd_length_y_mm;
  return c;
}

const vlp::CommandRegistrar kRegistrar("simulate", [](CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Simulate a scenario: capture.wav + truth.csv + receiver.toml");
  sub->add_option("scenario", opt->scenario, "Scenario TOML (see docs/scenario.md)")->required();
  sub->add_option("--out-dir", opt->out_dir, "Output directory")->required();
  sub->add_option("--true-calib", opt->true_calib,
                  "Also write the scenario's true calibration (calib.toml: lens, emitters, mean height, PSD)");
  sub->callback([opt] {
    if (opt->true_calib == "-") throw vlp::Error("--true-calib", "give a file: stdout carries the summary line");
    const vlp::sim::Scenario s = vlp::sim::LoadScenario(opt->scenario);
    std::error_code ec;
    std::filesystem::create_directories(opt->out_dir, ec);
    if (ec) throw vlp::Error(opt->out_dir, "cannot create directory: " + ec.message());
    const std::filesystem::path dir(opt->out_dir);
    // All three opened (and checked) before the simulation, committed after it.
    vlp::OutputFile wav_file((dir / "capture.wav").string(), {opt->scenario});
    vlp::OutputFile truth_file((dir / "truth.csv").string(), {opt->scenario});
    vlp::OutputFile receiver_file((dir / "receiver.toml").string(), {opt->scenario});
    std::unique_ptr<vlp::OutputFile> calib_file;
    if (!opt->true_calib.empty()) calib_file = std::make_unique<vlp::OutputFile>(opt->true_calib, std::vector<std::string>{opt->scenario});
    std::vector<vlp::sim::TruthRow> truth;
    vlp::capture::WavWriter wav(wav_file.stream(), wav_file.name(), static_cast<uint32_t>(s.sample_rate_hz), 4);
    vlp::Progress progress("simulate", vlp::sim::WindowPoses(s).size(), "windows");
    uint64_t frames_written = 0;
    const auto summary = vlp::sim::Simulate(
        s,
        [&](const int16_t* x, size_t frames) {
          wav.Write(x, frames);
          frames_written += frames;
          progress.Update(static_cast<size_t>(frames_written / s.window_samples));
        },
        &truth);
    progress.Finish();
    wav.Close();
    vlp::sim::WriteTruthCsv(truth_file.stream(), truth);
    vlp::sim::WriteReceiverToml(receiver_file.stream(), s);
    if (calib_file) vlp::calib::WriteCalibration(calib_file->stream(), TrueCalibration(s), "vlp simulate --true-calib");
    wav_file.Commit();
    truth_file.Commit();
    receiver_file.Commit();
    if (calib_file) calib_file->Commit();
    std::printf("simulated %ld windows (%llu frames), %llu samples clipped -> %s\n", summary.windows,
                static_cast<unsigned long long>(summary.frames),
                static_cast<unsigned long long>(summary.clipped_samples), opt->out_dir.c_str());
    vlp::FlushStdout();
  });
});

}  // namespace
