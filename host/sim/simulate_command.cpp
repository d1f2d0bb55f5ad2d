// `vlp simulate SCENARIO.toml --out-dir DIR`: capture.wav (X1 X2 Y1 Y2, 16-bit
// PCM), truth.csv and receiver.toml (for `vlp replay`).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "vlp/capture/wav_writer.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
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
    std::vector<vlp::sim::TruthRow> truth;
    vlp::capture::WavWriter wav((dir / "capture.wav").string(), static_cast<uint32_t>(s.sample_rate_hz), 4);
    const auto summary = vlp::sim::Simulate(
        s, [&](const int16_t* x, size_t frames) { wav.Write(x, frames); }, &truth);
    wav.Close();
    vlp::sim::WriteTruthCsv((dir / "truth.csv").string(), truth);
    vlp::sim::WriteReceiverToml((dir / "receiver.toml").string(), s);
    std::printf("simulated %ld windows (%llu frames), %llu samples clipped -> %s\n", summary.windows,
                static_cast<unsigned long long>(summary.frames),
                static_cast<unsigned long long>(summary.clipped_samples), opt->out_dir.c_str());
  });
});

}  // namespace
