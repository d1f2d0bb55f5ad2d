// `vlp decode STREAM [--candump] [--out FILE] [--counters] [--keep-going]`
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/input_file.h"
#include "vlp/common/output_file.h"
#include "vlp/common/warning_cap.h"
#include "vlp/decode/stream_decode.h"

namespace {

struct DecodeArgs {
  std::string stream;
  std::string out;
  bool candump = false;
  bool keep_going = false;
  std::string format = "csv";
  vlp::decode::DecodeOptions options;
};

void RunDecode(const DecodeArgs& args) {
  DecodeArgs a = args;
  a.options.format = a.format == "jsonl" ? vlp::rows::Format::kJsonl : vlp::rows::Format::kCsv;
  vlp::OutputFile output(a.out, {a.stream});
  std::ifstream in = vlp::OpenInputFile(a.stream, std::ios::binary);
  if (a.candump) vlp::SkipUtf8Bom(in);
  std::ostream& out = output.stream();
  vlp::WarningCap warnings(std::cerr, "vlp decode: " + a.stream);
  const vlp::decode::DecodeStats s =
      a.candump ? vlp::decode::DecodeCandumpLog(in, a.stream, out, warnings, a.options)
                : vlp::decode::DecodeUartStream(in, a.stream, out, warnings, a.options);
  warnings.Summary();
  if (s.configs == 0 && s.windows == 0 && s.rejected == 0)
    throw vlp::Error(a.stream, "no frames found");
  if (s.missing_frames > 0)
    std::cerr << "vlp decode: " << a.stream << ": " << s.missing_frames
              << " frames missing (sequence gaps)\n";
  if ((s.rejected > 0 || s.before_config > 0) && !a.keep_going)
    throw vlp::Error(a.stream, std::to_string(s.rejected) + " frames rejected, " +
                                   std::to_string(s.before_config) +
                                   " window reports before a stream config (--keep-going accepts)");
  output.Commit();
  vlp::FlushStdout();
}

vlp::CommandRegistrar reg("decode", [](CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  auto* sub = app.add_subcommand("decode", "Firmware frames (UART stream or candump log) -> impact rows, as `vlp replay` prints them");
  sub->add_option("STREAM", args->stream, "UART byte stream (COBS frames) or candump log")->required();
  sub->add_flag("--candump", args->candump, "STREAM is a SocketCAN candump log (classic or FD)");
  sub->add_option("--out", args->out, "write the rows here instead of stdout");
  sub->add_flag("--counters", args->options.counters, "add the link's column dropped_frames (docs/impact-rows.md)");
  sub->add_option("--format", args->format, "csv or jsonl (docs/impact-rows.md)")->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_option("--can-base", args->options.can_base, "CAN ID base (e.g. 0x100)")->check(vlp::cli::Count());
  sub->add_flag("--keep-going", args->keep_going, "exit 0 even if frames were rejected");
  sub->callback([args] { RunDecode(*args); });
});

}  // namespace
