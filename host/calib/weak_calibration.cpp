#include "vlp/calib/weak_calibration.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "vlp/calib/weak_calibration_costs.h"
#include "vlp/common/error.h"

namespace vlp::calib {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798;

struct EmitterBlocks {
  const SiteEmitter* site;
  double xy[2];
  double* z;  // own or shared block
  double own_z;
};

struct Bound {
  std::string name;
  double* block;
  int index;
  double lower, upper;
};

void CheckGeometry(const Site& site, const std::vector<CalibrationPosition>& positions, const std::string& path) {
  if (positions.size() < 3) throw Error(path, "need at least 3 receiver positions, got " + std::to_string(positions.size()));
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : positions) mean += Eigen::Vector2d(p.x_mm, p.y_mm);
  mean /= positions.size();
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : positions) {
    const Eigen::Vector2d d = Eigen::Vector2d(p.x_mm, p.y_mm) - mean;
    scatter += d * d.transpose();
  }
  const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter / positions.size()).eigenvalues();
  const double minor = std::sqrt(std::max(ev(0), 0.0)), major = std::sqrt(std::max(ev(1), 0.0));
  if (!(minor > std::max(1.0, 0.02 * major))) {
    throw Error(path, "calibration positions are collinear (spread " + std::to_string(minor) + " mm across vs " +
                          std::to_string(major) + " mm along); they must span an area");
  }
  for (const auto& p : positions) {
    for (const auto& i : p.impacts) {
      if (site.FindEmitter(i.emitter) == nullptr)
        throw Error(path, "position '" + p.name + "': emitter '" + i.emitter + "' is not in the site file");
      if (std::abs(i.x_mm) > site.psd_size_x_mm / 2 || std::abs(i.y_mm) > site.psd_size_y_mm / 2)
        throw Error(path, "position '" + p.name + "', emitter '" + i.emitter + "': impact point outside the PSD");
    }
  }
}

}  // namespace

WeakCalibrationResult CalibrateWeak(const Site& site, const std::vector<CalibrationPosition>& positions,
                                    const std::string& obs_path) {
  CheckGeometry(site, positions, obs_path);

  // Parameter blocks.
  double lens[4] = {site.f_nominal_mm, 0.0, 0.0, 0.0};
  double k2[1] = {0.0};
  double mis[3] = {0.0, 0.0, 0.0};
  double common_z = 0;
  std::map<std::string, EmitterBlocks> emitters;
  int z_count = 0;
  for (const auto& p : positions)
    for (const auto& i : p.impacts) {
      if (emitters.count(i.emitter)) continue;
      const SiteEmitter* s = site.FindEmitter(i.emitter);
      EmitterBlocks& b = emitters[i.emitter];
      b.site = s;
      b.xy[0] = s->xyz_mm[0];
      b.xy[1] = s->xyz_mm[1];
      b.own_z = s->xyz_mm[2];
      common_z += s->xyz_mm[2];
      ++z_count;
    }
  common_z /= z_count;
  double min_tol = 1e300;
  for (auto& [id, b] : emitters) {
    b.z = site.common_emitter_height ? &common_z : &b.own_z;
    min_tol = std::min(min_tol, b.site->tolerance_mm);
  }
  std::vector<std::array<double, 4>> poses(positions.size());
  for (size_t n = 0; n < positions.size(); ++n)
    poses[n] = {positions[n].x_mm, positions[n].y_mm, positions[n].z_mm, positions[n].yaw_deg / kDegPerRad};

  ceres::Problem problem;
  int impact_count = 0;
  for (size_t n = 0; n < positions.size(); ++n) {
    for (const auto& i : positions[n].impacts) {
      EmitterBlocks& b = emitters[i.emitter];
      ceres::LossFunction* loss = nullptr;
      if (site.robust_loss == "huber") loss = new ceres::HuberLoss(site.robust_scale);
      if (site.robust_loss == "cauchy") loss = new ceres::CauchyLoss(site.robust_scale);
      problem.AddResidualBlock(ImpactResidual::Create(i.x_mm, i.y_mm, site.impact_sigma_mm), loss, lens, k2, mis,
                               b.xy, b.z, poses[n].data());
      ++impact_count;
    }
  }
  // Pose priors; components with sigma 0 are held constant.
  int prior_count = 0;
  for (size_t n = 0; n < positions.size(); ++n) {
    const auto& p = positions[n];
    const double measured[4] = {p.x_mm, p.y_mm, p.z_mm, p.yaw_deg / kDegPerRad};
    const double sigma[4] = {p.sigma_xy_mm, p.sigma_xy_mm, p.sigma_z_mm, p.sigma_yaw_deg / kDegPerRad};
    std::vector<int> fixed;
    for (int k = 0; k < 4; ++k) {
      if (sigma[k] > 0) ++prior_count;
      else fixed.push_back(k);
    }
    if (fixed.size() == 4) {
      problem.SetParameterBlockConstant(poses[n].data());
      continue;
    }
    problem.AddResidualBlock(GaussianPrior<4>::Create(measured, sigma), nullptr, poses[n].data());
    if (!fixed.empty()) problem.SetManifold(poses[n].data(), new ceres::SubsetManifold(4, fixed));
  }
  if (site.emitter_prior && !site.fix_emitters) {
    for (auto& [id, b] : emitters) {
      const double s = b.site->tolerance_mm / std::sqrt(3.0);
      const double sxy[2] = {s, s};
      problem.AddResidualBlock(GaussianPrior<2>::Create(b.site->xyz_mm, sxy), nullptr, b.xy);
      if (!site.common_emitter_height) problem.AddResidualBlock(GaussianPrior<1>::Create(&b.site->xyz_mm[2], &s), nullptr, b.z);
      prior_count += site.common_emitter_height ? 2 : 3;
    }
    if (site.common_emitter_height) {
      const double s = min_tol / std::sqrt(3.0);
      const double measured = common_z;
      problem.AddResidualBlock(GaussianPrior<1>::Create(&measured, &s), nullptr, &common_z);
      ++prior_count;
    }
  }
  if (!site.fit_k2) problem.SetParameterBlockConstant(k2);

  // Bounds.
  const double mb = site.misalignment_bound_deg / kDegPerRad;
  std::vector<Bound> bounds = {
      {"f_mm", lens, 0, site.f_min_mm, site.f_max_mm},
      {"cx_mm", lens, 1, -site.center_bound_mm, site.center_bound_mm},
      {"cy_mm", lens, 2, -site.center_bound_mm, site.center_bound_mm},
      {"k1_per_mm2", lens, 3, -site.k1_bound_per_mm2, site.k1_bound_per_mm2},
      {"alpha_deg", mis, 0, -mb, mb},
      {"beta_deg", mis, 1, -mb, mb},
      {"gamma_deg", mis, 2, -mb, mb}};
  if (site.fit_k2) bounds.push_back({"k2_per_mm4", k2, 0, -site.k2_bound_per_mm4, site.k2_bound_per_mm4});
  for (auto& [id, b] : emitters) {
    if (site.fix_emitters) break;
    const double t = b.site->tolerance_mm;
    bounds.push_back({"emitter " + id + " x_mm", b.xy, 0, b.site->xyz_mm[0] - t, b.site->xyz_mm[0] + t});
    bounds.push_back({"emitter " + id + " y_mm", b.xy, 1, b.site->xyz_mm[1] - t, b.site->xyz_mm[1] + t});
  }
  if (site.fix_emitters) {
    for (auto& [id, b] : emitters) {
      problem.SetParameterBlockConstant(b.xy);
      problem.SetParameterBlockConstant(b.z);
    }
  } else if (site.common_emitter_height) {
    bounds.push_back({"common emitter z_mm", &common_z, 0, common_z - min_tol, common_z + min_tol});
  } else {
    for (auto& [id, b] : emitters)
      bounds.push_back({"emitter " + id + " z_mm", b.z, 0, b.site->xyz_mm[2] - b.site->tolerance_mm,
                        b.site->xyz_mm[2] + b.site->tolerance_mm});
  }
  for (const auto& b : bounds) {
    problem.SetParameterLowerBound(b.block, b.index, b.lower);
    problem.SetParameterUpperBound(b.block, b.index, b.upper);
  }
  const int free_model = static_cast<int>(bounds.size());
  if (2 * impact_count < free_model) {
    throw Error(obs_path, std::to_string(2 * impact_count) + " impact equations for " + std::to_string(free_model) +
                              " calibration parameters: take more positions or emitters");
  }

  // Multi-start: the nominal start plus random starts inside the bounded box.
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  std::mt19937 rng(site.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> start_values(bounds.size());
  for (size_t k = 0; k < bounds.size(); ++k) start_values[k] = bounds[k].block[bounds[k].index];
  const auto initial_poses = poses;

  WeakCalibrationResult result;
  double best_cost = 1e300;
  std::vector<double> best_values;
  std::vector<std::array<double, 4>> best_poses;
  for (int s = 0; s < site.starts; ++s) {
    for (size_t k = 0; k < bounds.size(); ++k) {
      const Bound& b = bounds[k];
      const double centre = start_values[k], half = 0.5 * (b.upper - b.lower);
      b.block[b.index] = s == 0 ? centre : std::clamp(centre + 0.5 * half * unit(rng), b.lower, b.upper);
    }
    poses = initial_poses;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    const double cost = summary.IsSolutionUsable() ? summary.final_cost : 1e300;
    result.start_costs.push_back(cost);
    if (cost < best_cost) {
      best_cost = cost;
      result.best_start = s;
      best_values.clear();
      for (const auto& b : bounds) best_values.push_back(b.block[b.index]);
      best_poses = poses;
    }
  }
  if (best_values.empty()) throw Error(obs_path, "calibration failed: no start gave a usable solution");
  for (size_t k = 0; k < bounds.size(); ++k) bounds[k].block[bounds[k].index] = best_values[k];
  poses = best_poses;

  Calibration& c = result.calibration;
  c.intrinsics = {lens[0], lens[1], lens[2], lens[3], k2[0]};
  c.misalignment = {mis[0], mis[1], mis[2]};
  c.impact_sigma_mm = site.impact_sigma_mm;
  double z_sum = 0;
  for (size_t n = 0; n < positions.size(); ++n) {
    z_sum += poses[n][2];
    result.poses.push_back({positions[n].name, poses[n][0], poses[n][1], poses[n][2], poses[n][3] * kDegPerRad});
  }
  c.plane_z_mm = z_sum / positions.size();

  // Reprojection RMS over impact residuals only (unweighted, micrometres).
  {
    double sum = 0;
    for (size_t n = 0; n < positions.size(); ++n)
      for (const auto& i : positions[n].impacts) {
        const EmitterBlocks& b = emitters[i.emitter];
        const double e[3] = {b.xy[0], b.xy[1], *b.z};
        const geometry::Pose<double> pose{poses[n][0], poses[n][1], poses[n][2], poses[n][3], 0, 0};
        double xp, yp, xc, yc;
        geometry::ProjectToPsdUndistorted(c.intrinsics, c.misalignment, pose, e, &xp, &yp);
        geometry::UndistortImpact(c.intrinsics, i.x_mm, i.y_mm, &xc, &yc);
        sum += (xp - xc) * (xp - xc) + (yp - yc) * (yp - yc);
      }
    c.reprojection_rms_um = 1000.0 * std::sqrt(sum / (2.0 * impact_count));
  }

  // Warnings: parameters on their bounds.
  for (const auto& b : bounds) {
    const double v = b.block[b.index], tol = 1e-6 * (b.upper - b.lower);
    if (v - b.lower < tol || b.upper - v < tol)
      c.warnings.push_back(b.name + " sits on its bound (" + (v - b.lower < tol ? "lower" : "upper") + ")");
  }

  // Conditioning: eigenvalues of J^T J of the free parameters, columns normalised.
  {
    std::vector<double*> all_blocks, free_blocks;
    problem.GetParameterBlocks(&all_blocks);
    for (double* b : all_blocks)
      if (!problem.IsParameterBlockConstant(b)) free_blocks.push_back(b);
    ceres::Problem::EvaluateOptions eval;
    eval.parameter_blocks = free_blocks;
    ceres::CRSMatrix crs;
    problem.Evaluate(eval, nullptr, nullptr, nullptr, &crs);
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(crs.num_cols, crs.num_cols);
    for (int r = 0; r < crs.num_rows; ++r)
      for (int a = crs.rows[r]; a < crs.rows[r + 1]; ++a)
        for (int b = crs.rows[r]; b < crs.rows[r + 1]; ++b) jtj(crs.cols[a], crs.cols[b]) += crs.values[a] * crs.values[b];
    const Eigen::VectorXd d = jtj.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = d.asDiagonal() * jtj * d.asDiagonal();
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled).eigenvalues();
    result.scaled_condition_number = ev(0) > 0 ? std::sqrt(ev(ev.size() - 1) / ev(0)) : INFINITY;
    if (!(result.scaled_condition_number < 1e8)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "ill-conditioned: scaled condition number %.3g (some parameters are not separable from these data)",
                    result.scaled_condition_number);
      c.warnings.push_back(text);
    }
  }

  // 1-sigma from ceres::Covariance (impact residuals are already whitened).
  {
    ceres::Covariance::Options copt;
    // SPARSE_QR: fails (-> warning) if the Jacobian is rank deficient. (DENSE_SVD
    // trips AddressSanitizer inside Debian's libceres: mixed Eigen allocators.)
    copt.algorithm_type = ceres::SPARSE_QR;
    ceres::Covariance covariance(copt);
    std::vector<std::pair<const double*, const double*>> blocks = {{lens, lens}, {mis, mis}};
    if (site.fit_k2) blocks.push_back({k2, k2});
    if (!site.fix_emitters) {
      for (auto& [id, b] : emitters) blocks.push_back({b.xy, b.xy});
      if (site.common_emitter_height) blocks.push_back({&common_z, &common_z});
      else
        for (auto& [id, b] : emitters) blocks.push_back({b.z, b.z});
    }
    if (covariance.Compute(blocks, &problem)) {
      double cl[16], cm[9], ck2 = 0, cxy[4], cz;
      covariance.GetCovarianceBlock(lens, lens, cl);
      covariance.GetCovarianceBlock(mis, mis, cm);
      if (site.fit_k2) covariance.GetCovarianceBlock(k2, k2, &ck2);
      c.sigma_f_mm = std::sqrt(cl[0]);
      c.sigma_cx_mm = std::sqrt(cl[5]);
      c.sigma_cy_mm = std::sqrt(cl[10]);
      c.sigma_k1 = std::sqrt(cl[15]);
      c.sigma_k2 = std::sqrt(ck2);
      c.sigma_alpha_deg = std::sqrt(cm[0]) * kDegPerRad;
      c.sigma_beta_deg = std::sqrt(cm[4]) * kDegPerRad;
      c.sigma_gamma_deg = std::sqrt(cm[8]) * kDegPerRad;
      for (auto& [id, b] : emitters) {
        EmitterPosition e{id, {b.xy[0], b.xy[1], *b.z}, {0, 0, 0}};
        if (!site.fix_emitters) {
          covariance.GetCovarianceBlock(b.xy, b.xy, cxy);
          covariance.GetCovarianceBlock(b.z, b.z, &cz);
          e.sigma_mm[0] = std::sqrt(cxy[0]);
          e.sigma_mm[1] = std::sqrt(cxy[3]);
          e.sigma_mm[2] = std::sqrt(cz);
        }
        c.emitters.push_back(e);
      }
    } else {
      c.warnings.push_back("ill-conditioned: ceres::Covariance failed, no uncertainties");
      for (auto& [id, b] : emitters) c.emitters.push_back({id, {b.xy[0], b.xy[1], *b.z}});
    }
  }
  return result;
}

}  // namespace vlp::calib
