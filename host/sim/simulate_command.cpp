// `vlp simulate SCENARIO.toml --out-dir DIR`: capture.wav (X1 X2 Y1 Y2, 16-bit
// PCM), truth.csv and receiver.toml (for `vlp replay`).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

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
};

const vlp::CommandRegistrar kRegistrar("simulate", [](CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Simulate a scenario: capture.wav + truth.csv + receiver.toml");
  sub->add_option("scenario", opt->scenario, "Scenario TOML (see docs/scenario.md)")->required();
  sub->add_option("--out-dir", opt->out_dir, "Output directory")->required();
  sub->callback([opt] {
    const vlp::sim::Scenario s = vlp::sim::LoadScenario(opt->scenario);
    std::error_code ec;
    std::filesystem::create_directories(opt->out_dir, ec);
    if (ec) throw vlp::Error(opt->out_dir, "cannot create directory: " + ec.message());
    const std::filesystem::path dir(opt->out_dir);
    // All three opened (and checked) before the simulation, committed after it.
    vlp::OutputFile wav_file((dir / "capture.wav").string(), {opt->scenario});
    vlp::OutputFile truth_file((dir / "truth.csv").string(), {opt->scenario});
    vlp::OutputFile receiver_file((dir / "receiver.toml").string(), {opt->scenario});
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
    wav_file.Commit();
    truth_file.Commit();
    receiver_file.Commit();
    std::printf("simulated %ld windows (%llu frames), %llu samples clipped -> %s\n", summary.windows,
                static_cast<unsigned long long>(summary.frames),
                static_cast<unsigned long long>(summary.clipped_samples), opt->out_dir.c_str());
    vlp::FlushStdout();
  });
});

}  // namespace
