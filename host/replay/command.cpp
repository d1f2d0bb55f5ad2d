// `vlp replay CAPTURE --config receiver.toml [--out FILE] [--format csv|jsonl]
// [--sample-rate-hz HZ] [--channel-amplitudes]`
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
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
  options.progress = true;  // vlp::Progress draws it only on a terminal and without --quiet
  vlp::OutputFile out(args.out_path, {options.capture_path, options.config_path});
  vlp::replay::RunReplay(options, out.stream(), std::cerr);
  out.Commit();
  vlp::FlushStdout();
}

vlp::CommandRegistrar registrar("replay", [](CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Replay a PSD capture (WAV or raw) through the receiver: one row per window and emitter");
  sub->add_option("capture", args->options.capture_path,
                  "Capture file (.wav, or .raw/.bin + sidecar .toml); - (stdin) or a FIFO is streamed")
      ->required();
  sub->add_option("--config", args->options.config_path, "receiver.toml")->required();
  sub->footer(
      "Environment: VLP_KERNEL=auto|portable|avx2 picks the fixed-point kernels (identical output;\n"
      "default: the fastest this CPU has).");
  sub->add_option("--out", args->out_path, "Output file (default: stdout)");
  sub->add_option("--format", args->format, "csv or jsonl (docs/impact-rows.md)")->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_flag("--channel-amplitudes", args->options.channel_amplitudes,
                "add each anode's tone amplitude (amplitude_x1..y2; frames do not carry them)");
  vlp::cli::AddRenamedOption(sub, "--sample-rate-hz", "--sample-rate", args->sample_rate_hz,
                             "Sample rate in Hz (raw captures; must match a WAV)", vlp::cli::Positive())
      ->default_str("");
  sub->callback([args] { Run(*args); });
});

}  // namespace
