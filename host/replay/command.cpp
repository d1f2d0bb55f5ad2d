// `vlp replay CAPTURE --config receiver.toml [--out FILE] [--format csv|jsonl]
// [--sample-rate HZ]`
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/replay/replay.h"

namespace {

struct ReplayArgs {
  vlp::replay::ReplayOptions options;
  std::string out_path;
  std::string format = "csv";
  double sample_rate_hz = 0;
};

void Run(const ReplayArgs& args) {
  vlp::replay::ReplayOptions options = args.options;
  options.format = args.format == "jsonl" ? vlp::replay::Format::kJsonl : vlp::replay::Format::kCsv;
  if (args.sample_rate_hz > 0) options.sample_rate_hz = args.sample_rate_hz;
  options.progress = ::isatty(STDERR_FILENO) != 0;
  if (args.out_path.empty()) {
    vlp::replay::RunReplay(options, std::cout, std::cerr);
    return;
  }
  // Written next to the target and renamed at the end: a failed replay
  // leaves an existing output file as it was.
  const std::string partial = args.out_path + ".partial";
  try {
    {
      std::ofstream out(partial);
      if (!out) throw vlp::Error(args.out_path, "cannot create file");
      vlp::replay::RunReplay(options, out, std::cerr);
      out.close();
      if (!out) throw vlp::Error(args.out_path, "write failed");
    }
    std::filesystem::rename(partial, args.out_path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
}

vlp::CommandRegistrar registrar("replay", [](CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Replay a PSD capture (WAV or raw) through the receiver: one row per window and emitter");
  sub->add_option("capture", args->options.capture_path, "Capture file (.wav, or .raw/.bin + sidecar .toml)")
      ->required();
  sub->add_option("--config", args->options.config_path, "receiver.toml")->required();
  sub->footer(
      "Environment: VLP_KERNEL=auto|portable|avx2 picks the fixed-point kernels (identical output;\n"
      "default: the fastest this CPU has).");
  sub->add_option("--out", args->out_path, "Output file (default: stdout)");
  sub->add_option("--format", args->format, "csv or jsonl")->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_option("--sample-rate", args->sample_rate_hz, "Sample rate in Hz (raw captures; must match a WAV)")
      ->check(CLI::PositiveNumber);
  sub->callback([args] { Run(*args); });
});

}  // namespace
