// `vlp live (--can IF | --serial DEV [--baud B] | --candump-file LOG | --uart-file BIN)
//           --calib calib.toml [--height-mm H | --compute-height] [--yaw-deg Y] [--level]
//           [--can-base 0x100] [--max-windows N] [--duration S] [--out FILE]`
#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "vlp/calib/calibration_file.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/live/candump_file_source.h"
#include "vlp/live/live_pipeline.h"
#include "vlp/live/live_run.h"
#include "vlp/live/serial_source.h"
#include "vlp/live/socket_can_source.h"
#include "vlp/live/stop_signal.h"
#include "vlp/live/uart_file_source.h"
#include "vlp/locate/locate_flags.h"

namespace {

struct LiveArgs {
  std::string can, serial, candump_file, uart_file;
  int baud = 921600;
  std::string calib, out;
  vlp::locate::LocateFlags flags;
  uint32_t can_base = vlp::protocol::kDefaultCanBase;
  size_t max_windows = 0;
  double duration_s = 0.0;
};

std::unique_ptr<vlp::live::FrameSource> OpenSource(const LiveArgs& a) {
  if (!a.can.empty()) return std::make_unique<vlp::live::SocketCanSource>(a.can);
  if (!a.serial.empty()) return std::make_unique<vlp::live::SerialSource>(a.serial, a.baud);
  if (!a.candump_file.empty()) return std::make_unique<vlp::live::CandumpFileSource>(a.candump_file);
  return std::make_unique<vlp::live::UartFileSource>(a.uart_file);
}

void RunLiveCommand(const LiveArgs& a) {
  if (a.duration_s < 0 || !std::isfinite(a.duration_s)) throw vlp::Error("--duration", "must be >= 0 seconds");
  const vlp::calib::Calibration calibration = vlp::calib::ReadCalibration(a.calib);
  const std::unique_ptr<vlp::live::FrameSource> source = OpenSource(a);
  std::ofstream file;
  if (!a.out.empty()) {
    file.open(a.out);
    if (!file) throw vlp::Error(a.out, "cannot open for writing");
  }
  std::ostream& out = a.out.empty() ? std::cout : file;
  vlp::live::LiveOptions options;
  options.locate = vlp::locate::ToLocateOptions(a.flags, calibration);
  options.can_base = a.can_base;
  options.joined_mid_stream = source->joins_mid_stream();
  options.max_windows = a.max_windows;
  vlp::live::LivePipeline pipeline(source->name(), calibration, options, out, std::cerr);
  pipeline.Header();
  vlp::live::StopOnSignal stop;
  vlp::live::RunLimits limits;
  limits.duration_s = a.duration_s;
  limits.stop = &stop.flag();
  const vlp::live::StopReason reason = vlp::live::RunLive(*source, pipeline, limits);
  out.flush();
  if (!out) throw vlp::Error(a.out.empty() ? "stdout" : a.out, "write failed");
  std::cerr << "vlp live: stopped: " << vlp::live::StopReasonText(reason) << '\n';
  pipeline.WriteSummary(std::cerr);
  if (pipeline.windows_written() == 0) {
    const size_t waiting = pipeline.stats().frames.before_config;
    throw vlp::Error(source->name(), waiting > 0 ? "no window located: " + std::to_string(waiting) +
                                                       " window reports came before any stream config "
                                                       "(the firmware repeats it every config_every windows)"
                                                 : std::string("no window reports received"));
  }
}

const vlp::CommandRegistrar kRegistrar("live", [](CLI::App& app) {
  auto args = std::make_shared<LiveArgs>();
  auto* sub = app.add_subcommand(
      "live",
      "Position the receiver live from the firmware's frames (SocketCAN, serial port, or a recorded\n"
      "candump log / UART capture): one `vlp locate` CSV line per window on stdout, flushed per line;\n"
      "warnings and a summary on stderr. Stops at end of input, --max-windows, --duration or Ctrl-C.");
  auto* input = sub->add_option_group("input", "where the frames come from (exactly one)");
  input->add_option("--can", args->can, "SocketCAN interface (classic and FD frames), e.g. can0");
  input->add_option("--serial", args->serial, "serial port with the UART stream, e.g. /dev/ttyACM0");
  input->add_option("--candump-file", args->candump_file, "recorded candump log (replay offline)");
  input->add_option("--uart-file", args->uart_file, "recorded UART byte stream (replay offline)");
  input->require_option(1);
  sub->add_option("--baud", args->baud, "serial baud rate (default 921600)");
  sub->add_option("--calib", args->calib, "calib.toml written by `vlp calibrate`")->required();
  vlp::locate::AddLocateFlags(sub, &args->flags);
  sub->add_option("--can-base", args->can_base, "CAN ID base (default 0x100)");
  sub->add_option("--max-windows", args->max_windows, "stop after N windows (0: no limit)");
  sub->add_option("--duration", args->duration_s, "stop after S seconds (0: no limit)");
  sub->add_option("--out", args->out, "write the fixes CSV here instead of stdout");
  sub->callback([args] { RunLiveCommand(*args); });
});

}  // namespace
