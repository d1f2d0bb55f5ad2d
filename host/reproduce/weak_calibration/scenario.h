// The simulated experiment of the weak-calibration paper (seed003): four
// ceiling emitters, 44 floor positions, a lens + PSD with misalignment and
// radial distortion, and per-measurement impact-point errors that stay fixed
// across runs (the paper re-used one set of measurements for its 100 runs).
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include "vlp/calib/observations_file.h"
#include "vlp/calib/site_file.h"
#include "vlp/geometry/receiver_model.h"

namespace vlp::reproduce::weak_calibration {

struct ScenarioOptions {
  double impact_sigma_um = 8.0;   // white impact-point error per measurement and axis
  // Pin-cushion non-linearity of the PSD, beyond both calibration models:
  // x_meas = x (1 - p y^2), y_meas = y (1 - p x^2) (mm, p in 1/mm^2).
  double psd_pincushion_per_mm2 = 1.0e-3;
  unsigned seed = 3;
};

struct Measurement {  // one receiver position, impacts of all four emitters
  geometry::Pose<double> truth;
  std::array<double, 4> x_mm, y_mm;
  std::array<bool, 4> on_psd;
};

class Scenario {
 public:
  explicit Scenario(const ScenarioOptions& options);

  // Emitter index 0..3 <-> paper emitter 1..4.
  const double* emitter(int index) const { return emitters_[index].data(); }
  const geometry::ReceiverIntrinsics<double>& intrinsics() const { return intrinsics_; }
  const geometry::Misalignment<double>& misalignment() const { return misalignment_; }
  const std::vector<Measurement>& floor() const { return floor_; }  // the 44 test positions
  double impact_sigma_mm() const { return options_.impact_sigma_um * 1e-3; }

  // A new measurement (fresh impact noise) of the given pose.
  Measurement Measure(const geometry::Pose<double>& pose, std::mt19937& rng) const;

  // Indices into floor() of the paper's 6 calibration points, and the 3x3 grid.
  static std::vector<int> SixCalibrationPoints();
  static std::vector<int> NineCalibrationPoints();

 private:
  ScenarioOptions options_;
  std::array<std::array<double, 3>, 4> emitters_;
  geometry::ReceiverIntrinsics<double> intrinsics_;
  geometry::Misalignment<double> misalignment_;
  std::vector<Measurement> floor_;
};

// Case 1-3 of Table 5: receiver position sigma and emitter bound.
struct CalibrationCase {
  int number;
  double receiver_sigma_mm;
  double emitter_bound_mm;
};
const std::array<CalibrationCase, 3>& Cases();

// The weak calibration's inputs for emitters `pair` at floor positions
// `points`: measured receiver poses (truth + N(0, sigma), yaw assumed -90 deg
// with sigma 2/sqrt(3) deg) and a site with emitter positions measured within
// +-bound (uniform). Random per run.
struct WeakInputs {
  calib::Site site;
  std::vector<calib::CalibrationPosition> positions;
};
WeakInputs MakeWeakInputs(const Scenario& scenario, const std::array<int, 2>& pair, const std::vector<int>& points,
                          const CalibrationCase& c, std::mt19937& rng);

// Formal calibration inputs: 50 well-spread positions (5 x 5 grid at two heights)
// measured afresh, exact poses and emitter positions, all four emitters, k2 fitted.
WeakInputs MakeFormalInputs(const Scenario& scenario, std::mt19937& rng);

std::string EmitterId(int index);  // "1".."4"

}  // namespace vlp::reproduce::weak_calibration
