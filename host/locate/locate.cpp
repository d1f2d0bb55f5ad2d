#include "vlp/locate/locate.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "vlp/locate/impact_noise.h"

namespace vlp::locate {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

Fix Failure(std::string why, int emitters) {
  Fix fix;
  fix.error = std::move(why);
  fix.emitters_used = emitters;
  fix.pose = {kNan, kNan, kNan, kNan, kNan, kNan};
  return fix;
}

// Checks the inputs and fills the undistorted impact point; false + reason on bad input.
bool Prepare(const ReceiverModel& model, EmitterObservation* o, std::string* why) {
  for (double v : {o->x_mm, o->y_mm, o->emitter_mm[0], o->emitter_mm[1], o->emitter_mm[2]}) {
    if (!std::isfinite(v)) {
      *why = "impact point or emitter position is not finite";
      return false;
    }
  }
  geometry::UndistortImpact(model.intrinsics, o->x_mm, o->y_mm, &o->xu_mm, &o->yu_mm);
  const double* c = o->covariance_mm2;
  o->whiten[0] = o->whiten[1] = o->whiten[2] = 0;
  if (c[0] != 0 || c[1] != 0 || c[2] != 0) {
    Eigen::Matrix2d measured;
    measured << c[0], c[1], c[1], c[2];
    const Eigen::Matrix2d j = UndistortionJacobian(model.intrinsics, o->x_mm, o->y_mm);
    const Eigen::Matrix2d undistorted = j * measured * j.transpose();
    const Eigen::LLT<Eigen::Matrix2d> llt(undistorted);
    if (!measured.allFinite() || llt.info() != Eigen::Success || !(llt.matrixL()(1, 1) > 0)) {
      *why = "impact point covariance is not positive definite";
      return false;
    }
    const Eigen::Matrix2d w = llt.matrixL().solve(Eigen::Matrix2d::Identity());  // L^-1, lower triangular
    o->whiten[0] = w(0, 0);
    o->whiten[1] = w(1, 0);
    o->whiten[2] = w(1, 1);
  }
  return true;
}

// W^-1 of an observation's whitening (impact-noise units back to mm).
Eigen::Matrix2d Unwhitening(const ReceiverModel& model, const EmitterObservation& o) {
  const double* w = o.whiten;
  if (w[0] == 0 && w[1] == 0 && w[2] == 0) return model.impact_sigma_mm * Eigen::Matrix2d::Identity();
  Eigen::Matrix2d m;
  m << w[0], 0, w[1], w[2];
  return m.inverse();
}

// Horizontal offset per unit height (body frame, level receiver) towards the emitter.
Eigen::Vector2d SlopeOfRay(const ReceiverModel& model, const EmitterObservation& o) {
  double ray[3];
  geometry::ImpactToBodyRay(model.intrinsics, model.misalignment, o.x_mm, o.y_mm, ray);
  return {ray[0] / ray[2], ray[1] / ray[2]};
}

Eigen::Vector2d Rotate2(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Maps the free parameters' covariance into the 6x6 (x, y, z, yaw, roll, pitch) one.
template <int P>
void StoreCovariance(const Eigen::Matrix<double, P, P>& cov, Fix* fix) {
  static const int kIndex[4][6] = {{0, 1}, {0, 1, 3}, {0, 1, 2, 3}, {0, 1, 2, 3, 4, 5}};
  const int layout = P == 2 ? 0 : P == 3 ? 1 : P == 4 ? 2 : 3;
  for (int i = 0; i < P; ++i)
    for (int j = 0; j < P; ++j) fix->covariance(kIndex[layout][i], kIndex[layout][j]) = cov(i, j);
}

// The calibration's share of a fix's covariance: each calibrated parameter
// moved by h (its 1-sigma) changes the whitened residuals by h g_k (a
// central difference at the solution x), which moves the least-squares
// solution by -(J^T J)^-1 J^T g_k h; with G = [g_k] and C the calibration's
// covariance, the fix's share is A C A^T, A = (J^T J)^-1 J^T G (first order,
// as ceres::Covariance is).
template <int R, int P>
Eigen::Matrix<double, P, P> CalibrationCovariance(const ReceiverModel& model, const EmitterObservation* obs, int n,
                                                  double fixed_z, double fixed_yaw,
                                                  const Eigen::Matrix<double, P, 1>& x,
                                                  const Eigen::Matrix<double, R, P>& jacobian,
                                                  const Eigen::Matrix<double, P, P>& cov) {
  using Parameter = CalibrationUncertainty::Parameter;
  const CalibrationUncertainty* u = model.calibration.get();
  if (u == nullptr || u->parameter.empty()) return Eigen::Matrix<double, P, P>::Zero();
  const int m = static_cast<int>(u->parameter.size());
  // The parameters this fix depends on: the receiver's, and its emitters' coordinates.
  std::vector<int> used;
  for (int k = 0; k < m; ++k) {
    bool in = u->parameter[k] != Parameter::kEmitterCoordinate;
    for (int i = 0; i < n && !in; ++i)
      for (int d = 0; d < 3; ++d) in = in || obs[i].calibrated[d] == k;
    if (in && u->covariance(k, k) > 0) used.push_back(k);
  }
  if (used.empty()) return Eigen::Matrix<double, P, P>::Zero();
  Eigen::Matrix<double, R, Eigen::Dynamic> g(2 * n, static_cast<int>(used.size()));
  std::vector<EmitterObservation> moved;
  Eigen::Matrix<double, R, 1> plus(2 * n), minus(2 * n);
  for (size_t column = 0; column < used.size(); ++column) {
    const int k = used[column];
    const double h = std::sqrt(u->covariance(k, k));
    for (const double sign : {1.0, -1.0}) {
      ReceiverModel perturbed = model;
      moved.assign(obs, obs + n);
      const double step = sign * h;
      switch (u->parameter[k]) {
        case Parameter::kF: perturbed.intrinsics.f_mm += step; break;
        case Parameter::kCx: perturbed.intrinsics.cx_mm += step; break;
        case Parameter::kCy: perturbed.intrinsics.cy_mm += step; break;
        case Parameter::kK1: perturbed.intrinsics.k1 += step; break;
        case Parameter::kK2: perturbed.intrinsics.k2 += step; break;
        case Parameter::kAlpha: perturbed.misalignment.alpha_rad += step; break;
        case Parameter::kBeta: perturbed.misalignment.beta_rad += step; break;
        case Parameter::kGamma: perturbed.misalignment.gamma_rad += step; break;
        case Parameter::kEmitterCoordinate:
          for (auto& o : moved)
            for (int d = 0; d < 3; ++d)
              if (o.calibrated[d] == k) o.emitter_mm[d] += step;
          break;
      }
      std::string why;
      for (auto& o : moved)
        if (!Prepare(perturbed, &o, &why)) return Eigen::Matrix<double, P, P>::Zero();
      const PoseResidual<R, P> functor(perturbed, moved.data(), n, fixed_z, fixed_yaw);
      Eigen::Matrix<double, R, 1>& r = sign > 0 ? plus : minus;
      if (!functor(x.data(), r.data()) || !r.allFinite()) return Eigen::Matrix<double, P, P>::Zero();
    }
    g.col(static_cast<int>(column)) = (plus - minus) / (2 * h);
  }
  Eigen::MatrixXd c(used.size(), used.size());
  for (size_t a = 0; a < used.size(); ++a)
    for (size_t b = 0; b < used.size(); ++b) c(a, b) = u->covariance(used[a], used[b]);
  const Eigen::Matrix<double, P, Eigen::Dynamic> a = cov * (jacobian.transpose() * g);
  return a * c * a.transpose();
}

template <int R, int P>
Fix Refine(const ReceiverModel& model, const EmitterObservation* obs, int n, double fixed_z,
           double fixed_yaw, Eigen::Matrix<double, P, 1> x) {
  using Functor = PoseResidual<R, P>;
  const Functor functor(model, obs, n, fixed_z, fixed_yaw);
  ceres::TinySolverAutoDiffFunction<Functor, R, P> cost(functor);
  ceres::TinySolver<ceres::TinySolverAutoDiffFunction<Functor, R, P>> solver;
  solver.options.max_num_iterations = P == 6 ? 200 : 50;
  solver.options.gradient_tolerance = 1e-16;
  solver.options.parameter_tolerance = 1e-12;
  solver.options.function_tolerance = 1e-14;
  solver.options.cost_threshold = 1e-18;  // whitened: (1e-9 of an impact's sigma)^2
  solver.Solve(cost, &x);

  Eigen::Matrix<double, R, 1> r(2 * n);
  Eigen::Matrix<double, R, P> jacobian(2 * n, P);
  if (!x.allFinite() || !cost(x.data(), r.data(), jacobian.data()) || !r.allFinite())
    return Failure("an emitter is behind the receiver at the solution (no valid projection)", n);

  Fix fix;
  fix.ok = true;
  fix.emitters_used = n;
  fix.free_parameters = P;
  fix.pose = functor.PoseFrom(x.data());
  fix.pose.yaw_rad = std::remainder(fix.pose.yaw_rad, 2.0 * kPi);  // (-pi, pi]
  Eigen::Matrix<double, R, 1> raw(2 * n);
  functor.Unwhitened(x.data(), raw.data());
  fix.residual_um = 1000.0 * std::sqrt(raw.squaredNorm() / (2.0 * n));
  fix.chi2 = r.squaredNorm();
  fix.dof = 2 * n - P;
  const Eigen::Matrix<double, P, P> jtj = jacobian.transpose() * jacobian;
  // Observability on the column-scaled Jacobian: millimetres and radians
  // differ by the lever arm (~1e6 in J^T J for emitters 3 m away), which
  // must not count as degeneracy; a direction no emitter constrains must.
  const Eigen::Matrix<double, P, 1> column_norm = jtj.diagonal().cwiseSqrt();
  if (!(column_norm.minCoeff() > 0)) {
    return Failure("geometry is degenerate (pose not observable from these emitters)", n);
  }
  const Eigen::Matrix<double, P, 1> inv_norm = column_norm.cwiseInverse();
  const Eigen::Matrix<double, P, P> scaled = inv_norm.asDiagonal() * jtj * inv_norm.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, P, P>> eig(scaled);
  if (!(eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(P - 1))) {
    return Failure("geometry is degenerate (pose not observable from these emitters)", n);
  }
  const Eigen::Matrix<double, P, P> cov = jtj.inverse();
  StoreCovariance<P>(cov + CalibrationCovariance<R, P>(model, obs, n, fixed_z, fixed_yaw, x, jacobian, cov), &fix);
  // HDOP: the same Jacobian with each impact's noise 1 mm across its ray at
  // the emitter (f / distance on the PSD): rows (distance / f) W^-1 J_w.
  Eigen::Matrix<double, R, P> geometric(2 * n, P);
  for (int i = 0; i < n; ++i) {
    const double* e = obs[i].emitter_mm;
    const double distance =
        std::sqrt(std::pow(e[0] - fix.pose.x_mm, 2) + std::pow(e[1] - fix.pose.y_mm, 2) + std::pow(e[2] - fix.pose.z_mm, 2));
    geometric.template middleRows<2>(2 * i) =
        (distance / model.intrinsics.f_mm) * Unwhitening(model, obs[i]) * jacobian.template middleRows<2>(2 * i);
  }
  const Eigen::Matrix<double, P, P> geometric_cov = (geometric.transpose() * geometric).inverse();
  fix.hdop = std::sqrt(geometric_cov(0, 0) + geometric_cov(1, 1));
  return fix;
}

// Closed-form lens height for two emitters seen by a level receiver: the
// horizontal emitter separation must equal the separation of the rays at the
// emitters' heights. Returns NaN if no physical solution.
double HeightFromTwoRays(const Eigen::Vector2d& s1, const Eigen::Vector2d& s2, const double e1[3],
                         const double e2[3]) {
  const Eigen::Vector2d d(e2[0] - e1[0], e2[1] - e1[1]);
  const Eigen::Vector2d a = e2[2] * s2 - e1[2] * s1;
  const Eigen::Vector2d c = s2 - s1;
  // |a - z c|^2 = |d|^2
  const double qa = c.squaredNorm(), qb = -2.0 * a.dot(c), qc = a.squaredNorm() - d.squaredNorm();
  const double disc = qb * qb - 4 * qa * qc;
  if (!(qa > 0) || !(disc >= 0)) return kNan;
  const double sq = std::sqrt(disc);
  const double roots[2] = {(-qb - sq) / (2 * qa), (-qb + sq) / (2 * qa)};
  const double ceiling = std::min(e1[2], e2[2]);
  double best = kNan;
  for (double z : roots)
    if (z < ceiling && !(z > best)) best = z;  // lowest root below both emitters
  return best;
}

}  // namespace

Fix LocateOneEmitter(const ReceiverModel& model, EmitterObservation o, double height_mm, double yaw_rad) {
  std::string why;
  if (!Prepare(model, &o, &why)) return Failure(why, 1);
  if (!std::isfinite(height_mm) || !std::isfinite(yaw_rad))
    return Failure("1-emitter fix needs a finite known height and yaw", 1);
  const double dz = o.emitter_mm[2] - height_mm;
  if (!(dz > 0)) return Failure("emitter is not above the receiver (emitter z <= lens height)", 1);
  const Eigen::Vector2d h = Rotate2(yaw_rad, dz * SlopeOfRay(model, o));
  Eigen::Vector2d x(o.emitter_mm[0] - h.x(), o.emitter_mm[1] - h.y());
  return Refine<2, 2>(model, &o, 1, height_mm, yaw_rad, x);
}

Fix LocateTwoEmitters(const ReceiverModel& model, EmitterObservation a, EmitterObservation b,
                      const LocateOptions& options) {
  std::string why;
  if (!Prepare(model, &a, &why) || !Prepare(model, &b, &why)) return Failure(why, 2);
  const Eigen::Vector2d d(b.emitter_mm[0] - a.emitter_mm[0], b.emitter_mm[1] - a.emitter_mm[1]);
  if (d.norm() < 1.0) return Failure("the two emitters have the same x, y (yaw not observable)", 2);
  const Eigen::Vector2d sa = SlopeOfRay(model, a), sb = SlopeOfRay(model, b);
  double z = options.height_mm;
  if (options.height_mode == HeightMode::kComputed) {
    z = HeightFromTwoRays(sa, sb, a.emitter_mm, b.emitter_mm);
    if (!std::isfinite(z)) return Failure("no receiver height explains both impact points", 2);
  } else if (!std::isfinite(z)) {
    return Failure("known height is not finite", 2);
  }
  if (!(a.emitter_mm[2] - z > 0) || !(b.emitter_mm[2] - z > 0))
    return Failure("an emitter is not above the receiver (emitter z <= lens height)", 2);
  const Eigen::Vector2d ha = (a.emitter_mm[2] - z) * sa, hb = (b.emitter_mm[2] - z) * sb;
  const Eigen::Vector2d hd = hb - ha;
  if (hd.norm() < 1e-9 * d.norm()) return Failure("both emitters are seen in the same direction", 2);
  const double yaw = std::remainder(std::atan2(d.y(), d.x()) - std::atan2(hd.y(), hd.x()), 2.0 * kPi);
  const Eigen::Vector2d pa = Eigen::Vector2d(a.emitter_mm[0], a.emitter_mm[1]) - Rotate2(yaw, ha);
  const Eigen::Vector2d pb = Eigen::Vector2d(b.emitter_mm[0], b.emitter_mm[1]) - Rotate2(yaw, hb);
  const Eigen::Vector2d p = 0.5 * (pa + pb);
  const EmitterObservation obs[2] = {a, b};
  if (options.height_mode == HeightMode::kComputed) {
    return Refine<4, 4>(model, obs, 2, z, yaw, Eigen::Vector4d(p.x(), p.y(), z, yaw));
  }
  return Refine<4, 3>(model, obs, 2, z, yaw, Eigen::Vector3d(p.x(), p.y(), yaw));
}

namespace {

// The two emitters farthest apart horizontally: the best-conditioned pair
// for an initial guess.
std::pair<int, int> MostSeparatedPair(const std::vector<EmitterObservation>& obs) {
  const int n = static_cast<int>(obs.size());
  int best_i = 0, best_j = 1;
  double best = -1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx = obs[i].emitter_mm[0] - obs[j].emitter_mm[0];
      const double dy = obs[i].emitter_mm[1] - obs[j].emitter_mm[1];
      if (dx * dx + dy * dy > best) best = dx * dx + dy * dy, best_i = i, best_j = j;
    }
  return {best_i, best_j};
}

}  // namespace

Fix LocateFullPose(const ReceiverModel& model, std::vector<EmitterObservation> obs) {
  const int n = static_cast<int>(obs.size());
  if (n < 3) return Failure("full pose needs at least 3 emitters", n);
  std::string why;
  for (auto& o : obs)
    if (!Prepare(model, &o, &why)) return Failure(why, n);
  // Initial guess: the most separated pair, level receiver, computed height.
  const auto [best_i, best_j] = MostSeparatedPair(obs);
  LocateOptions pair_options;
  pair_options.height_mode = HeightMode::kComputed;
  const Fix guess = LocateTwoEmitters(model, obs[best_i], obs[best_j], pair_options);
  if (!guess.ok) return Failure("initial guess failed: " + guess.error, n);
  Eigen::Matrix<double, 6, 1> x;
  x << guess.pose.x_mm, guess.pose.y_mm, guess.pose.z_mm, guess.pose.yaw_rad, 0.0, 0.0;
  return Refine<Eigen::Dynamic, 6>(model, obs.data(), n, 0.0, 0.0, x);
}

Fix LocateLevel(const ReceiverModel& model, std::vector<EmitterObservation> obs, const LocateOptions& options) {
  const int n = static_cast<int>(obs.size());
  if (n < 2) return Failure("a level fix needs at least 2 emitters", n);
  std::string why;
  for (auto& o : obs)
    if (!Prepare(model, &o, &why)) return Failure(why, n);
  const auto [best_i, best_j] = MostSeparatedPair(obs);
  const Fix guess = LocateTwoEmitters(model, obs[best_i], obs[best_j], options);
  if (!guess.ok) return Failure("initial guess failed: " + guess.error, n);
  const auto& g = guess.pose;
  if (options.height_mode == HeightMode::kComputed) {
    Eigen::Matrix<double, 4, 1> x(g.x_mm, g.y_mm, g.z_mm, g.yaw_rad);
    return Refine<Eigen::Dynamic, 4>(model, obs.data(), n, 0.0, 0.0, x);
  }
  Eigen::Matrix<double, 3, 1> x(g.x_mm, g.y_mm, g.yaw_rad);
  return Refine<Eigen::Dynamic, 3>(model, obs.data(), n, options.height_mm, 0.0, x);
}

Fix Locate(const ReceiverModel& model, const std::vector<EmitterObservation>& obs,
           const LocateOptions& options) {
  switch (obs.size()) {
    case 0:
      return Failure("no valid emitter in this window", 0);
    case 1:
      if (!options.yaw_known) return Failure("only 1 valid emitter and no known yaw (give --yaw-deg)", 1);
      return LocateOneEmitter(model, obs[0], options.height_mm, options.yaw_rad);
    case 2:
      return LocateTwoEmitters(model, obs[0], obs[1], options);
    default:
      return options.level ? LocateLevel(model, obs, options) : LocateFullPose(model, obs);
  }
}

}  // namespace vlp::locate
