// `vlp live (--can IF | --serial DEV [--baud B] | --candump-file LOG | --uart-file BIN)
//           --calib calib.toml [--height-mm H | --compute-height] [--yaw-deg Y] [--level]
//           [--can-base 0x100] [--max-windows N] [--duration-s S] [--out FILE]
//           [--sync-chip C --sync-line N] [--http [ADDR:]PORT [--http-bind ADDR] [--http-linger-s S]]
//           [--mavlink URL [--mavlink-message M] [--mavlink-frame F] [--mavlink-sysid N]]`
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "vlp/calib/calibration_file.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/warning_cap.h"
#include "vlp/live/candump_file_source.h"
#include "vlp/live/epoch_listener.h"
#ifdef VLP_HAVE_GPIOD
#include "vlp/live/gpiod_lines.h"
#endif
#include "vlp/live/live_pipeline.h"
#include "vlp/live/live_run.h"
#include "vlp/live/serial_source.h"
#include "vlp/live/socket_can_source.h"
#include "vlp/live/stop_signal.h"
#include "vlp/live/uart_file_source.h"
#include "vlp/locate/locate_flags.h"
#ifdef VLP_HAVE_MAVLINK
#include "vlp/mavlink/mavlink_options.h"
#endif
#ifdef VLP_HAVE_MAP
#include "vlp/map/map_server.h"
#endif

namespace {

struct LiveArgs {
  std::string can, serial, candump_file, uart_file;
  int baud = 921600;
  std::string calib, out;
  vlp::locate::LocateFlags flags;
  uint32_t can_base = vlp::protocol::kDefaultCanBase;
  size_t max_windows = 0;
  double duration_s = 0.0;
  std::string sync_chip = "gpiochip0";
  int sync_line = -1;
#ifdef VLP_HAVE_MAVLINK
  vlp::mavlink::MavlinkArgs mavlink;
#endif
  std::string http, http_bind;
  double http_linger_s = 0.0;
};

// The live map (docs/live-map.md), if --http asks for it.
std::unique_ptr<vlp::live::FixSink> OpenMap(const LiveArgs& a, const vlp::calib::Calibration& calibration) {
  if (a.http.empty()) {
    if (!a.http_bind.empty()) throw vlp::Error("--http-bind", "needs --http [ADDR:]PORT");
    if (a.http_linger_s > 0) throw vlp::Error("--http-linger-s", "needs --http [ADDR:]PORT");
    return nullptr;
  }
#ifdef VLP_HAVE_MAP
  vlp::map::MapOptions options;
  vlp::map::ParseHttpEndpoint(a.http, &options.address, &options.port);
  if (!a.http_bind.empty()) {
    if (a.http.find(':') != std::string::npos && options.address != a.http_bind)
      throw vlp::Error("--http-bind", a.http_bind + " and --http " + a.http + " name two addresses");
    options.address = a.http_bind;
  }
  auto map = std::make_unique<vlp::map::MapServer>(calibration, options);
  std::cerr << "vlp live: map: " << map->url() << '\n';
  return map;
#else
  (void)calibration;
  throw vlp::Error("--http", "this vlp is built without cpp-httplib (apt install libcpp-httplib-dev)");
#endif
}

// At the end of the run: the map serves --http-linger-s more (Ctrl-C ends
// it), then lets its clients read the end, stops and says what it sent.
struct MapCloser {
  vlp::live::FixSink* sink;
  const LiveArgs& a;
  const std::atomic<bool>& stop;
  ~MapCloser() {
#ifdef VLP_HAVE_MAP
    auto* map = static_cast<vlp::map::MapServer*>(sink);  // OpenMap's
    if (map == nullptr) return;
    map->Linger(a.http_linger_s, &stop);
    map->Stop();
    std::cerr << "vlp live: map: " << map->events() << " fix events";
    if (map->skipped_events() > 0) std::cerr << ", " << map->skipped_events() << " skipped for clients that fell behind";
    if (map->refused_streams() > 0) std::cerr << ", " << map->refused_streams() << " event streams refused (too many)";
    std::cerr << '\n';
#endif
  }
};

// The epoch line, if --sync-line names one.
std::unique_ptr<vlp::live::EpochListener> OpenEpochs(const LiveArgs& a) {
  if (a.sync_line < 0) return nullptr;
#ifdef VLP_HAVE_GPIOD
  return std::make_unique<vlp::live::EpochListener>(
      vlp::live::OpenGpioRisingEdges(a.sync_chip, static_cast<unsigned>(a.sync_line)));
#else
  throw vlp::Error("--sync-line", "this vlp is built without libgpiod (apt install libgpiod-dev)");
#endif
}

std::unique_ptr<vlp::live::FrameSource> OpenSource(const LiveArgs& a) {
  if (!a.can.empty()) return std::make_unique<vlp::live::SocketCanSource>(a.can);
  if (!a.serial.empty()) return std::make_unique<vlp::live::SerialSource>(a.serial, a.baud);
  if (!a.candump_file.empty()) return std::make_unique<vlp::live::CandumpFileSource>(a.candump_file);
  return std::make_unique<vlp::live::UartFileSource>(a.uart_file);
}

void RunLiveCommand(const LiveArgs& a) {
  if (a.duration_s < 0 || !std::isfinite(a.duration_s)) throw vlp::Error("--duration-s", "must be >= 0 seconds");
#ifdef VLP_HAVE_MAVLINK
  const vlp::mavlink::SinkOptions mavlink_options = vlp::mavlink::ToSinkOptions(a.mavlink);  // a bad URL: before any work
#endif
  std::vector<std::string> inputs{a.calib};
  if (!a.flags.frames.empty()) inputs.push_back(a.flags.frames);
  for (const std::string* in : {&a.serial, &a.candump_file, &a.uart_file})
    if (!in->empty()) inputs.push_back(*in);
  vlp::OutputFile output(a.out, inputs);
  const vlp::calib::Calibration calibration = vlp::calib::ReadCalibration(a.calib);
  const std::unique_ptr<vlp::live::FrameSource> source = OpenSource(a);
  const std::unique_ptr<vlp::live::EpochListener> epochs = OpenEpochs(a);
  const std::unique_ptr<vlp::live::FixSink> map = OpenMap(a, calibration);
  std::ostream& out = output.stream();
  vlp::live::LiveOptions options;
  std::vector<std::string> notes;
  options.locate = vlp::locate::ToLocateOptions(a.flags, calibration, &notes);
  options.frames = vlp::locate::ReadFramesFlag(a.flags);
  for (const std::string& n : notes) std::cerr << "vlp live: note: " << n << '\n';
  options.can_base = a.can_base;
  options.joined_mid_stream = source->joins_mid_stream();
  options.max_windows = a.max_windows;
  options.epochs = epochs.get();
#ifdef VLP_HAVE_MAVLINK
  std::unique_ptr<vlp::mavlink::MavlinkSink> mavlink;
  if (!a.mavlink.url.empty()) {
    vlp::mavlink::SinkOptions sink_options = mavlink_options;
    if (options.frames) sink_options.pose_axes = options.frames->output.axes;  // --frames: NED poses sent as they are
    std::vector<std::string> site{a.calib};
    if (!a.flags.frames.empty()) site.push_back(a.flags.frames);
    sink_options.reset_counter = vlp::mavlink::ResetCounterOf(site);
    mavlink = std::make_unique<vlp::mavlink::MavlinkSink>(sink_options);
    options.sinks.push_back(mavlink.get());
  }
#endif
  if (map) options.sinks.push_back(map.get());
  vlp::WarningCap warnings(std::cerr, "vlp live: " + source->name());
  vlp::live::LivePipeline pipeline(source->name(), calibration, options, out, warnings);
  pipeline.Header();
  vlp::live::StopOnSignal stop;
  vlp::live::RunLimits limits;
  limits.duration_s = a.duration_s;
  limits.stop = &stop.flag();
  // However the run ends (after the summary, the output kept or not): the
  // map serves --http-linger-s more, then lets its clients read the end.
  const MapCloser map_closer{map.get(), a, stop.flag()};
  std::string failure;
  const vlp::live::StopReason reason = vlp::live::RunLive(*source, pipeline, limits, &failure);
  out.flush();
  if (!out) throw vlp::Error(output.name(), "write failed");
  warnings.Summary();
  std::cerr << "vlp live: stopped: " << vlp::live::StopReasonText(reason) << '\n';
  pipeline.WriteSummary(std::cerr);
#ifdef VLP_HAVE_MAVLINK
  if (mavlink) mavlink->WriteSummary(std::cerr);
#endif
  if (epochs) {
    std::cerr << "vlp live: " << a.sync_chip << " line " << a.sync_line << ": " << epochs->edges_seen()
              << " epoch edges\n";
  }
  if (reason == vlp::live::StopReason::kSourceFailed) {
    // The fixes before the failure are good: they are kept, and the run fails.
    if (pipeline.windows_written() > 0) output.Commit();
    throw vlp::Error(failure);
  }
  if (pipeline.windows_written() == 0) {
    const size_t waiting = pipeline.stats().frames.before_config;
    throw vlp::Error(source->name(), waiting > 0 ? "no window located: " + std::to_string(waiting) +
                                                       " window reports came before any stream config "
                                                       "(the firmware repeats it every config_every windows)"
                                                 : std::string("no window reports received"));
  }
  output.Commit();
  // As `vlp locate`: a run where no window could be located fails (exit 2);
  // its lines, each with its status and the reason in `detail`, are kept.
  if (pipeline.stats().fixes == 0) {
    throw vlp::Error(source->name(), "no window could be located (" + pipeline.stats().first_no_fix + ")");
  }
}

const vlp::CommandRegistrar kRegistrar("live", [](CLI::App& app) {
  auto args = std::make_shared<LiveArgs>();
  auto* sub = app.add_subcommand(
      "live",
      "Position the receiver live from the firmware's frames (SocketCAN, serial port, or a recorded\n"
      "candump log / UART capture): one `vlp locate` CSV line per window on stdout, flushed per line;\n"
      "warnings and a summary on stderr. Stops at end of input, --max-windows, --duration-s or Ctrl-C.");
  auto* input = sub->add_option_group("input", "where the frames come from (exactly one)");
  input->add_option("--can", args->can, "SocketCAN interface (classic and FD frames), e.g. can0");
  input->add_option("--serial", args->serial, "serial port with the UART stream, e.g. /dev/ttyACM0");
  input->add_option("--candump-file", args->candump_file, "recorded candump log (replay offline)");
  input->add_option("--uart-file", args->uart_file, "recorded UART byte stream (replay offline)");
  input->require_option(1);
  sub->add_option("--baud", args->baud, "serial baud rate")->check(vlp::cli::Count(1));
  sub->add_option("--calib", args->calib, "calib.toml written by `vlp calibrate`")->required();
  vlp::locate::AddLocateFlags(sub, &args->flags);
  sub->add_option("--can-base", args->can_base, "CAN ID base (e.g. 0x100)")->check(vlp::cli::Count());
  sub->add_option("--max-windows", args->max_windows, "stop after N windows (0: no limit)")
      ->check(vlp::cli::Count());
  vlp::cli::AddRenamedOption(sub, "--duration-s", "--duration", args->duration_s, "stop after S seconds (0: no limit)",
                             vlp::cli::NonNegative());
  sub->add_option("--out", args->out, "write the fixes CSV here instead of stdout");
  sub->add_option("--sync-chip", args->sync_chip, "GPIO chip of the epoch line (default gpiochip0)");
  // -1 (the default) is no line; below it, a typo, not "off".
  sub->add_option("--sync-line", args->sync_line,
                  "the firmware's epoch line: stamp each fix with its window's capture time from its edges\n"
                  "(t_host_ns..; without it (-1), from the frames' arrival minus the assumed link latency)")
      ->check(vlp::cli::Count(-1));
#ifdef VLP_HAVE_MAVLINK
  vlp::mavlink::AddMavlinkOptions(sub, &args->mavlink);
#endif
  sub->add_option("--http", args->http,
                  "serve the live map (docs/live-map.md) on [ADDR:]PORT, e.g. 8080 or 127.0.0.1:8080\n"
                  "(address 127.0.0.1 unless given; port 0: any free port, its URL on stderr)");
  sub->add_option("--http-bind", args->http_bind,
                  "the map's address (default 127.0.0.1; 0.0.0.0: every interface, unauthenticated)");
  sub->add_option("--http-linger-s", args->http_linger_s,
                  "keep serving the map S seconds after the run ends (then at most 2 s more while\n"
                  "connected pages read the end; Ctrl-C ends it)")
      ->check(vlp::cli::NonNegative())
      ->capture_default_str();
  sub->callback([args] { RunLiveCommand(*args); });
});

}  // namespace
