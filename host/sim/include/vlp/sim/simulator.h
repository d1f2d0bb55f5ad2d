// Scenario -> sampled PSD anode signals (int16, interleaved X1 X2 Y1 Y2) and
// per-window ground truth. Window by window: the receiver pose is held for a
// window; each emitter's spots split over the anodes (pin-cushion); the sum
// passes the PSD's first-order response; ambient light, Appendix-A noise
// (level set from each window's noiseless signal power) and the ADC follow.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "vlp/sim/scenario.h"

namespace vlp::sim {

// The faults a truth row can carry (TruthRow::faults, bits).
enum TruthFault : unsigned {
  kFaultDark = 1,        // the emitter is dark
  kFaultOccluded = 2,    // its line of sight is blocked for part or all of the window
  kFaultReflection = 4,  // wall light reaches the PSD
  kFaultDrift = 8,       // its frequency drifts
  kFaultClipping = 16,   // the window has a clipping burst
};
// "none", or the names ("dark", "occluded", "reflection", "drift", "clipping") joined by '+'.
std::string FaultNames(unsigned faults);

struct TruthRow {
  long window = 0;
  double t_s = 0.0;  // window start
  int emitter = 0;
  double true_x_mm = 0.0, true_y_mm = 0.0;  // NaN when the LOS spot misses the PSD
  double incidence_deg = 0.0, irradiance_deg = 0.0;
  geometry::Pose<double> pose{};
  // What the receiver gets of this emitter in the window, faults included.
  double los_fraction = 1.0;  // fraction of the window's samples whose line of sight is not occluded
  double received_ua = 0.0;   // the emitter's mean photocurrent over the four anodes: direct x los_fraction + wall
  double centroid_x_mm = 0.0, centroid_y_mm = 0.0;  // photocurrent-weighted centroid of its spots; NaN without light
  double reflected_fraction = 0.0;  // share of received_ua from the wall; NaN without light
  double frequency_hz = 0.0;        // the tone's frequency at the window's centre (drift, clock error)
  uint64_t clipped_samples = 0;     // channel-samples of the window at an ADC rail (every emitter's row)
  unsigned faults = 0;              // TruthFault bits
};

struct SimulationSummary {
  long windows = 0;
  uint64_t frames = 0;
  uint64_t clipped_samples = 0;
};

// Runs the scenario; `sink` receives each window's interleaved samples.
SimulationSummary Simulate(const Scenario& s,
                           const std::function<void(const int16_t* interleaved, size_t frames)>& sink,
                           std::vector<TruthRow>* truth);

void WriteTruthCsv(std::ostream& f, const std::vector<TruthRow>& rows);
// The receiver configuration `vlp replay` reads back.
void WriteReceiverToml(std::ostream& f, const Scenario& s);

}  // namespace vlp::sim
