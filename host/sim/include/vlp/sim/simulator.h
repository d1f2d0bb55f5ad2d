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

struct TruthRow {
  long window = 0;
  double t_s = 0.0;  // window start
  int emitter = 0;
  double true_x_mm = 0.0, true_y_mm = 0.0;  // NaN when the LOS spot misses the PSD
  double incidence_deg = 0.0, irradiance_deg = 0.0;
  geometry::Pose<double> pose{};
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
