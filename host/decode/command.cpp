// `vlp decode STREAM [--candump] [--out FILE] [--counters] [--keep-going]`
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/decode/stream_decode.h"

namespace {

struct DecodeArgs {
  std::string stream;
  std::string out;
  bool candump = false;
  bool keep_going = false;
  vlp::decode::DecodeOptions options;
};

void RunDecode(const DecodeArgs& a) {
  std::ifstream in(a.stream, std::ios::binary);
  if (!in) throw vlp::Error(a.stream, "cannot open");
  std::ofstream file;
  if (!a.out.empty()) {
    file.open(a.out);
    if (!file) throw vlp::Error(a.out, "cannot create");
  }
  std::ostream& out = a.out.empty() ? std::cout : file;
  const vlp::decode::DecodeStats s =
      a.candump ? vlp::decode::DecodeCandumpLog(in, a.stream, out, std::cerr, a.options)
                : vlp::decode::DecodeUartStream(in, a.stream, out, std::cerr, a.options);
  out.flush();
  if (s.configs == 0 && s.windows == 0 && s.rejected == 0)
    throw vlp::Error(a.stream, "no frames found");
  if (s.missing_frames > 0)
    std::cerr << "vlp decode: " << a.stream << ": " << s.missing_frames
              << " frames missing (sequence gaps)\n";
  if ((s.rejected > 0 || s.before_config > 0) && !a.keep_going)
    throw vlp::Error(a.stream, std::to_string(s.rejected) + " frames rejected, " +
                                   std::to_string(s.before_config) +
                                   " window reports before a stream config (--keep-going accepts)");
}

vlp::CommandRegistrar reg("decode", [](CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  auto* sub = app.add_subcommand("decode", "Firmware frames (UART stream or candump log) -> replay CSV");
  sub->add_option("STREAM", args->stream, "UART byte stream (COBS frames) or candump log")->required();
  sub->add_flag("--candump", args->candump, "STREAM is a SocketCAN candump log (classic or FD)");
  sub->add_option("--out", args->out, "write the CSV here instead of stdout");
  sub->add_flag("--counters", args->options.counters,
                "append first_sample,clipped_samples,overruns_total,missing_samples,dropped_frames");
  sub->add_option("--can-base", args->options.can_base, "CAN ID base (default 0x100)");
  sub->add_flag("--keep-going", args->keep_going, "exit 0 even if frames were rejected");
  sub->callback([args] { RunDecode(*args); });
});

}  // namespace
