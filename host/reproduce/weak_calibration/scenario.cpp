#include "scenario.h"
#include "vlp/geometry/angle_units.h"

#include <cmath>

namespace vlp::reproduce::weak_calibration {
namespace {

using vlp::geometry::kRadiansPerDegree;
constexpr double kLensZ = 100.0;     // receiver lens height above the floor (mm)
constexpr double kCeilingZ = 2900.0; // emitter height (mm)
constexpr double kPsdHalf = 4.5;     // 9 x 9 mm PSD

}  // namespace

std::string EmitterId(int index) { return std::to_string(index + 1); }

Scenario::Scenario(const ScenarioOptions& options) : options_(options) {
  // Emitter 2 in the centre, 1, 3, 4 in corners (pairs 2-4: centre + corner; 3-4: two corners).
  emitters_ = {{{-600.0, 600.0, kCeilingZ + 4.0},
                {0.0, 0.0, kCeilingZ},
                {-600.0, -600.0, kCeilingZ - 3.0},
                {600.0, 600.0, kCeilingZ + 2.0}}};
  intrinsics_ = {8.12, 0.08, -0.05, 1.2e-3, 1.0e-5};  // k2 is beyond the weak model (k1 only)
  misalignment_ = {0.5 * kRadiansPerDegree, -0.7 * kRadiansPerDegree, 0.3 * kRadiansPerDegree};
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> yaw_jitter(-2.0, 2.0);
  // 44 positions: 11 columns x 4 rows, receiver turned to about -90 deg (+-2).
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 11; ++col) {
      const geometry::Pose<double> pose{-500.0 + 100.0 * col, -450.0 + 300.0 * row, kLensZ,
                                        (-90.0 + yaw_jitter(rng)) * kRadiansPerDegree, 0, 0};
      floor_.push_back(Measure(pose, rng));
    }
}

Measurement Scenario::Measure(const geometry::Pose<double>& pose, std::mt19937& rng) const {
  std::normal_distribution<double> noise(0.0, impact_sigma_mm());
  Measurement m{pose, {}, {}, {}};
  for (int j = 0; j < 4; ++j) {
    double x = 0, y = 0;
    const bool ok = geometry::ProjectToPsd(intrinsics_, misalignment_, pose, emitters_[j].data(), &x, &y);
    const double p = options_.psd_pincushion_per_mm2;
    m.x_mm[j] = x * (1.0 - p * y * y) + noise(rng);
    m.y_mm[j] = y * (1.0 - p * x * x) + noise(rng);
    m.on_psd[j] = ok && std::abs(m.x_mm[j]) < kPsdHalf && std::abs(m.y_mm[j]) < kPsdHalf;
  }
  return m;
}

std::vector<int> Scenario::SixCalibrationPoints() {
  // Corners and two points near the centre (paper Figure 6): index = row * 11 + col.
  return {0 * 11 + 0, 0 * 11 + 10, 3 * 11 + 0, 3 * 11 + 10, 1 * 11 + 4, 2 * 11 + 6};
}

std::vector<int> Scenario::NineCalibrationPoints() {
  std::vector<int> points;
  for (int row : {0, 2, 3})
    for (int col : {0, 5, 10}) points.push_back(row * 11 + col);
  return points;
}

const std::array<CalibrationCase, 3>& Cases() {
  static const std::array<CalibrationCase, 3> cases = {{{1, 5.0, 20.0}, {2, 10.0, 30.0}, {3, 20.0, 40.0}}};
  return cases;
}

namespace {

calib::Site BaseSite(const Scenario& scenario) {
  calib::Site site;
  site.psd_size_x_mm = site.psd_size_y_mm = 2 * kPsdHalf;
  site.f_nominal_mm = 8.0;  // datasheet value; the truth is 8.12
  site.f_min_mm = 7.5;
  site.f_max_mm = 8.5;
  site.center_bound_mm = 0.5;
  site.k1_bound_per_mm2 = 0.01;
  site.misalignment_bound_deg = 2.0;
  site.impact_sigma_mm = scenario.impact_sigma_mm();
  site.starts = 4;
  return site;
}

}  // namespace

WeakInputs MakeWeakInputs(const Scenario& scenario, const std::array<int, 2>& pair, const std::vector<int>& points,
                          const CalibrationCase& c, std::mt19937& rng) {
  WeakInputs in{BaseSite(scenario), {}};
  std::uniform_real_distribution<double> emitter_error(-c.emitter_bound_mm, c.emitter_bound_mm);
  for (int j : pair) {
    calib::SiteEmitter e{EmitterId(j), {}, c.emitter_bound_mm};
    for (int k = 0; k < 3; ++k) e.xyz_mm[k] = scenario.emitter(j)[k] + emitter_error(rng);
    in.site.emitters.push_back(e);
  }
  std::normal_distribution<double> position_error(0.0, c.receiver_sigma_mm);
  for (int index : points) {
    const Measurement& m = scenario.floor()[index];
    calib::CalibrationPosition p{"p" + std::to_string(index),
                                 m.truth.x_mm + position_error(rng),
                                 m.truth.y_mm + position_error(rng),
                                 m.truth.z_mm + position_error(rng),
                                 -90.0,  // the paper fixes the rotation at -90 deg (truth -92..-88)
                                 c.receiver_sigma_mm,
                                 c.receiver_sigma_mm,
                                 2.0 / std::sqrt(3.0),
                                 {}};
    for (int j : pair) p.impacts.push_back({EmitterId(j), m.x_mm[j], m.y_mm[j]});
    in.positions.push_back(p);
  }
  return in;
}

WeakInputs MakeFormalInputs(const Scenario& scenario, std::mt19937& rng) {
  WeakInputs in{BaseSite(scenario), {}};
  in.site.fit_k2 = true;
  in.site.emitter_prior = false;
  in.site.fix_emitters = true;  // exact truth
  in.site.starts = 1;           // exact poses and emitters: the nominal start converges
  for (int j = 0; j < 4; ++j) {
    calib::SiteEmitter e{EmitterId(j), {scenario.emitter(j)[0], scenario.emitter(j)[1], scenario.emitter(j)[2]},
                         1.0};
    in.site.emitters.push_back(e);
  }
  std::uniform_real_distribution<double> yaw(-180.0, 180.0);
  int n = 0;
  for (double z : {kLensZ, 1100.0})
    for (double y = -600.0; y <= 600.0; y += 300.0)
      for (double x = -600.0; x <= 600.0; x += 300.0) {
        const geometry::Pose<double> pose{x, y, z, yaw(rng) * kRadiansPerDegree, 0, 0};
        const Measurement m = scenario.Measure(pose, rng);
        calib::CalibrationPosition p{"f" + std::to_string(n++), x, y, z, pose.yaw_rad / kRadiansPerDegree, 0, 0, 0, {}};
        for (int j = 0; j < 4; ++j)
          if (m.on_psd[j]) p.impacts.push_back({EmitterId(j), m.x_mm[j], m.y_mm[j]});
        if (!p.impacts.empty()) in.positions.push_back(p);
      }
  return in;
}

}  // namespace vlp::reproduce::weak_calibration
