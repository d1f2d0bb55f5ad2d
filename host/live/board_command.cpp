// `vlp board reset --chip C --line N [--active-low] [--pulse-ms 10]`
// `vlp board sync  --chip C --line N [--count 10] [--timeout-s 2]`
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/live/board_actions.h"
#include "vlp/live/gpiod_lines.h"
#include "vlp/live/stop_signal.h"

namespace {

struct BoardArgs {
  std::string chip = "gpiochip0";
  unsigned line = 0;
  bool active_low = false;
  int pulse_ms = 10;
  size_t count = 10;
  double timeout_s = 2.0;
};

void RunReset(const BoardArgs& a) {
  if (a.pulse_ms < 0) throw vlp::Error("--pulse-ms", "must be >= 0");
  const auto line = vlp::live::OpenGpioOutput(a.chip, a.line, a.active_low);
  vlp::live::PulseReset(*line, std::chrono::milliseconds(a.pulse_ms));
  std::fprintf(stderr, "vlp board: %s line %u: reset pulse of %d ms (%s)\n", a.chip.c_str(), a.line, a.pulse_ms,
               a.active_low ? "active low" : "active high");
}

void RunSync(const BoardArgs& a) {
  if (!(a.timeout_s > 0)) throw vlp::Error("--timeout-s", "must be > 0");
  const auto input = vlp::live::OpenGpioRisingEdges(a.chip, a.line);
  vlp::live::StopOnSignal stop;
  std::printf("pulse,t_s,interval_ms\n");
  vlp::FlushStdout();  // flushed per line, and a failed write stops the run
  std::chrono::nanoseconds last{0};
  const auto collection = vlp::live::CollectEpochs(
      *input, a.count, std::chrono::milliseconds(static_cast<long>(a.timeout_s * 1000)), &stop.flag(),
      [&](size_t n, std::chrono::nanoseconds t) {
        const double t_s = std::chrono::duration<double>(t).count();
        if (n == 1) std::printf("%zu,%.9f,\n", n, t_s);
        else std::printf("%zu,%.9f,%.6f\n", n, t_s, std::chrono::duration<double, std::milli>(t - last).count());
        vlp::FlushStdout();
        last = t;
      });
  const std::string where = a.chip + " line " + std::to_string(a.line);
  if (collection.timestamps.empty() && !collection.interrupted) {
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%g", a.timeout_s);
    throw vlp::Error(where, std::string("no rising edge within ") + seconds + " s");
  }
  const vlp::live::EpochPeriod p = vlp::live::MeasurePeriod(collection.timestamps);
  std::fprintf(stderr, "vlp board: %s: %zu pulses", where.c_str(), collection.timestamps.size());
  if (p.intervals > 0)
    std::fprintf(stderr, ", period %.6f ms (min %.6f, max %.6f, std %.6f ms, %zu intervals)", p.mean_s * 1e3,
                 p.min_s * 1e3, p.max_s * 1e3, p.std_s * 1e3, p.intervals);
  if (collection.timed_out) std::fprintf(stderr, "; stopped: no edge for %g s", a.timeout_s);
  std::fprintf(stderr, "\n");
}

void AddLineOptions(CLI::App* sub, BoardArgs& a) {
  sub->add_option("--chip", a.chip, "GPIO chip: name, /dev path, label or number");
  sub->add_option("--line", a.line, "line offset on the chip")->required()->check(vlp::cli::Count());
}

const vlp::CommandRegistrar kRegistrar("board", [](CLI::App& app) {
  auto args = std::make_shared<BoardArgs>();
  auto* board = app.add_subcommand("board", "Drive the receiver board's GPIO lines (libgpiod): reset, epoch sync");
  board->require_subcommand(1);
  auto* reset = board->add_subcommand("reset", "Pulse the MCU reset line");
  AddLineOptions(reset, *args);
  reset->add_flag("--active-low", args->active_low, "the line resets when low (e.g. NRST)");
  reset->add_option("--pulse-ms", args->pulse_ms, "pulse length (ms)")->check(vlp::cli::Count());
  reset->callback([args] { RunReset(*args); });
  auto* sync = board->add_subcommand(
      "sync", "Timestamp the firmware's per-window epoch pulses (rising edges) and measure their period;\n"
              "CSV pulse,t_s,interval_ms on stdout (kernel timestamps), the period on stderr");
  AddLineOptions(sync, *args);
  sync->add_option("--count", args->count, "stop after N pulses (0: until Ctrl-C or timeout)")
      ->check(vlp::cli::Count());
  sync->add_option("--timeout-s", args->timeout_s, "give up after this long without an edge (s)")
      ->check(vlp::cli::Positive());
  sync->callback([args] {
    RunSync(*args);
    vlp::FlushStdout();
  });
});

}  // namespace
