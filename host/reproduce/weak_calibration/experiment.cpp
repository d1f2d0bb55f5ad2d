#include "experiment.h"
#include "vlp/geometry/angle_units.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vlp::reproduce::weak_calibration {
namespace {

using vlp::geometry::kRadiansPerDegree;

locate::ReceiverModel Model(const calib::Calibration& c) {
  locate::ReceiverModel m;
  m.intrinsics = c.intrinsics;
  m.misalignment = c.misalignment;
  m.impact_sigma_mm = c.impact_sigma_mm;
  return m;
}

locate::EmitterObservation Observation(const calib::Calibration& c, const Measurement& m, int j) {
  const calib::EmitterPosition* e = c.FindEmitter(EmitterId(j));
  return {{e->xyz_mm[0], e->xyz_mm[1], e->xyz_mm[2]}, m.x_mm[j], m.y_mm[j], 0, 0};
}

}  // namespace

ErrorStats Summarise(std::vector<double> errors, int failures) {
  ErrorStats s;
  s.failures = failures;
  s.errors = std::move(errors);
  const double n = static_cast<double>(s.errors.size());
  if (n == 0) return s;
  s.mean = std::accumulate(s.errors.begin(), s.errors.end(), 0.0) / n;
  double ss = 0;
  for (double e : s.errors) ss += (e - s.mean) * (e - s.mean);
  s.std = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.max = *std::max_element(s.errors.begin(), s.errors.end());
  return s;
}

ErrorStats EvaluatePositioning(const Scenario& scenario, const calib::Calibration& calibration,
                               const std::array<int, 2>& pair, locate::HeightMode height_mode) {
  const locate::ReceiverModel model = Model(calibration);
  locate::LocateOptions options;
  options.height_mode = height_mode;
  options.height_mm = calibration.plane_z_mm;
  std::vector<double> errors;
  int failures = 0;
  for (const Measurement& m : scenario.floor()) {
    if (!m.on_psd[pair[0]] || !m.on_psd[pair[1]]) continue;
    const locate::Fix fix = locate::LocateTwoEmitters(model, Observation(calibration, m, pair[0]),
                                                      Observation(calibration, m, pair[1]), options);
    if (!fix.ok) {
      ++failures;
      continue;
    }
    errors.push_back(std::hypot(fix.pose.x_mm - m.truth.x_mm, fix.pose.y_mm - m.truth.y_mm));
  }
  return Summarise(std::move(errors), failures);
}

ErrorStats EvaluateRotation(const Scenario& scenario, const calib::Calibration& calibration) {
  const locate::ReceiverModel model = Model(calibration);
  locate::LocateOptions options;
  options.height_mode = locate::HeightMode::kKnown;
  options.height_mm = calibration.plane_z_mm;
  std::mt19937 rng(404);
  std::vector<double> errors;
  int failures = 0;
  for (double yaw_deg = -107.0; yaw_deg <= -73.0 + 1e-9; yaw_deg += 1.0) {
    const geometry::Pose<double> pose{scenario.emitter(1)[0], scenario.emitter(1)[1], 100.0, yaw_deg * kRadiansPerDegree, 0, 0};
    const Measurement m = scenario.Measure(pose, rng);
    const locate::Fix fix =
        locate::LocateTwoEmitters(model, Observation(calibration, m, 0), Observation(calibration, m, 3), options);
    if (!fix.ok) {
      ++failures;
      continue;
    }
    errors.push_back(std::abs(std::remainder(fix.pose.yaw_rad - pose.yaw_rad, 2 * geometry::kPi)) / kRadiansPerDegree);
  }
  return Summarise(std::move(errors), failures);
}

}  // namespace vlp::reproduce::weak_calibration
