// A simulation scenario (TOML, documented in docs/scenario.md): emitters,
// receiver (lens, PSD, front end, ADC), noise, optional wall, and the receiver's
// motion as held poses or a straight/circular path; and the faults (a dark
// emitter, occlusions, a wall reflection, frequency drift, clipping bursts). Parsing is strict: a
// missing required key, a wrong type or an unknown key is a vlp::Error naming
// the file and the key.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vlp/config/receiver_params.h"
#include "vlp/geometry/receiver_parameters.h"
#include "vlp/sim/channel.h"
#include "vlp/sim/emitter.h"
#include "vlp/sim/receiver.h"

namespace vlp {
class TomlDocument;
}

namespace vlp::sim {

enum class NoiseKind { kNone, kSnrDbHz, kSnrDb, kRms };

struct NoiseSpec {
  NoiseKind kind = NoiseKind::kNone;
  double snr = 0.0;           // dBHz or dB
  double bandwidth_hz = 0.0;  // for dBHz; 0 -> fs/2
  double rms_ua = 0.0;        // absolute, per channel
};

struct HeldPose {
  geometry::Pose<double> pose{};  // mm, radians
  int windows = 1;
};

struct Path {
  enum class Kind { kLine, kCircle } kind = Kind::kLine;
  std::array<double, 3> from_mm{}, to_mm{};  // line
  std::array<double, 3> centre_mm{};         // circle (in a horizontal plane)
  double radius_mm = 0.0;
  double duration_s = 0.0;                   // circle
  double speed_mm_s = 0.0;
  double yaw_rad = 0.0, roll_rad = 0.0, pitch_rad = 0.0;
};

// A fault: the line of sight of one emitter blocked (its wall reflection still
// arrives), for samples with from_s <= t < to_s, or for the windows whose
// receiver position (x, y of the window's pose) lies in a rectangle.
struct Occlusion {
  int emitter = 0;
  enum class Kind { kTime, kRegion } kind = Kind::kTime;
  double from_s = 0.0, to_s = 0.0;  // kTime
  double x_min_mm = 0.0, x_max_mm = 0.0, y_min_mm = 0.0, y_max_mm = 0.0;  // kRegion
};

// A fault: ADC clipping bursts. In windows first_window + k every_windows the
// four anodes sit at one rail for `samples` samples from offset_samples on.
struct ClippingBursts {
  long every_windows = 1;
  long first_window = 0;
  size_t samples = 1;
  size_t offset_samples = 0;
  bool high_rail = true;
  bool InWindow(long w) const { return w >= first_window && (w - first_window) % every_windows == 0; }
};

struct Scenario {
  std::string file;
  double sample_rate_hz = 1e6;
  size_t window_samples = 10000;
  uint64_t seed = 1;
  std::string method = "iq";
  bool method_given = false;  // absent: "cdma" for Kasami emitters, else "iq"
  Receiver receiver;
  NoiseSpec noise;
  std::vector<Emitter> emitters;
  std::optional<Wall> wall;
  std::vector<Occlusion> occlusions;
  std::optional<ClippingBursts> clipping;
  std::vector<HeldPose> poses;
  std::optional<Path> path;
};

// Reads and checks the scenario, including ReceiverParamsOf().
Scenario LoadScenario(const std::string& path);
Scenario ReadScenario(const TomlDocument& doc);

// The receiver settings the scenario implies (what simulate writes to
// receiver.toml). vlp::Error naming the scenario file if they cannot be
// written exactly (a sample rate not in whole Hz, a frequency not in whole
// mHz) or config::Validate() refuses them (docs/receiver-toml.md).
config::ReceiverParams ReceiverParamsOf(const Scenario& s);

// The receiver pose of every window (held poses expanded, or the path sampled
// at each window's centre time).
std::vector<geometry::Pose<double>> WindowPoses(const Scenario& s);

}  // namespace vlp::sim
