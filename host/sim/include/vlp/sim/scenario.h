// A simulation scenario (TOML, documented in docs/scenario.md): emitters,
// receiver (lens, PSD, front end, ADC), noise, optional wall, and the receiver's
// motion as held poses or a straight/circular path. Parsing is strict: a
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
