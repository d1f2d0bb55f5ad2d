// Weak calibration, in the steps of Ceres' examples/bundle_adjuster.cc: the
// parameter blocks (BuildParameterBlocks), the residuals and priors that make
// the problem (AddImpactResiduals, AddPosePriors, AddEmitterPriors), the box
// it is solved in (SetBounds), the solver (SetSolverOptions, SolveMultiStart),
// then what is reported: the estimates, their statistics (reprojection RMS,
// bound and conditioning warnings) and their 1-sigma (AddCovariance). The
// order of the Problem calls is kept as one function had it: Ceres orders its
// parameter blocks by first use, and the results are compared bit for bit.
// All blocks live in one array, in a fixed order: ceres::Covariance orders its
// columns by the blocks' addresses, which (for blocks on the stack and in
// separate heap nodes, as before) depended on the allocator's state, so the
// 1-sigma values changed in their last bits with the heap's history.
#include "vlp/calib/weak_calibration.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <utility>

#include "vlp/calib/weak_calibration_costs.h"
#include "vlp/common/error.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::calib {
namespace {

using vlp::geometry::kDegreesPerRadian;

struct EmitterBlocks {
  const SiteEmitter* site;
  double* xy;     // [2]
  double* z;      // own_z or the common height
  double* own_z;  // [1]
};

// Every parameter block Ceres adjusts, as pointers into `values` (laid out:
// lens, k2, misalignment, common z, per emitter x, y, z, per position pose).
// Addressed by pointer, so never copied.
struct ParameterBlocks {
  std::vector<double> values;
  double* lens = nullptr;      // [4] f, cx, cy, k1 (mm, 1/mm^2)
  double* k2 = nullptr;        // [1]
  double* mis = nullptr;       // [3] alpha, beta, gamma (rad)
  double* common_z = nullptr;  // [1]
  std::map<std::string, EmitterBlocks> emitters;  // by id: iteration order is fixed
  double min_tolerance_mm = 1e300;  // of the emitters seen
  double* poses = nullptr;     // [4 per position] x, y, z (mm), yaw (rad)
  size_t num_poses = 0;

  double* pose(size_t n) const { return poses + 4 * n; }
  std::vector<double> SavePoses() const { return std::vector<double>(poses, poses + 4 * num_poses); }
  void RestorePoses(const std::vector<double>& saved) { std::copy(saved.begin(), saved.end(), poses); }

  ParameterBlocks() = default;
  ParameterBlocks(const ParameterBlocks&) = delete;
  ParameterBlocks& operator=(const ParameterBlocks&) = delete;
};

// One bounded model parameter: block[index] in [lower, upper].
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

// Building blocks: the nominal lens, no misalignment, the emitters as
// measured (their z own or one common mean height), the poses as measured.
void BuildParameterBlocks(const Site& site, const std::vector<CalibrationPosition>& positions, ParameterBlocks* p) {
  // The emitters seen, in the order they are first seen (the common height's sum).
  std::vector<const SiteEmitter*> seen;
  for (const auto& position : positions)
    for (const auto& i : position.impacts) {
      if (p->emitters.count(i.emitter)) continue;
      p->emitters[i.emitter].site = site.FindEmitter(i.emitter);
      seen.push_back(p->emitters[i.emitter].site);
    }
  p->num_poses = positions.size();
  p->values.assign(4 + 1 + 3 + 1 + 3 * p->emitters.size() + 4 * p->num_poses, 0.0);
  double* next = p->values.data();
  const auto take = [&next](size_t n) { return std::exchange(next, next + n); };
  p->lens = take(4);
  p->k2 = take(1);
  p->mis = take(3);
  p->common_z = take(1);
  p->lens[0] = site.f_nominal_mm;
  for (auto& [id, b] : p->emitters) {
    b.xy = take(2);
    b.own_z = take(1);
    b.xy[0] = b.site->xyz_mm[0];
    b.xy[1] = b.site->xyz_mm[1];
    *b.own_z = b.site->xyz_mm[2];
    b.z = site.common_emitter_height ? p->common_z : b.own_z;
    p->min_tolerance_mm = std::min(p->min_tolerance_mm, b.site->tolerance_mm);
  }
  for (const SiteEmitter* s : seen) *p->common_z += s->xyz_mm[2];
  *p->common_z /= static_cast<int>(seen.size());
  p->poses = take(4 * p->num_poses);
  for (size_t n = 0; n < positions.size(); ++n) {
    double* pose = p->pose(n);
    pose[0] = positions[n].x_mm;
    pose[1] = positions[n].y_mm;
    pose[2] = positions[n].z_mm;
    pose[3] = positions[n].yaw_deg / kDegreesPerRadian;
  }
}

// The site's robust loss for the impact residuals (nullptr: plain squares).
ceres::LossFunction* MakeLoss(const Site& site) {
  if (site.robust_loss == "huber") return new ceres::HuberLoss(site.robust_scale);
  if (site.robust_loss == "cauchy") return new ceres::CauchyLoss(site.robust_scale);
  return nullptr;
}

// Residuals: eq. 6 for every impact point. Returns their number.
int AddImpactResiduals(const Site& site, const std::vector<CalibrationPosition>& positions, ParameterBlocks* p,
                       ceres::Problem* problem) {
  int impact_count = 0;
  for (size_t n = 0; n < positions.size(); ++n) {
    for (const auto& i : positions[n].impacts) {
      EmitterBlocks& b = p->emitters[i.emitter];
      problem->AddResidualBlock(ImpactResidual::Create(i.x_mm, i.y_mm, site.impact_sigma_mm), MakeLoss(site), p->lens,
                                p->k2, p->mis, b.xy, b.z, p->pose(n));
      ++impact_count;
    }
  }
  return impact_count;
}

// Priors on the poses (their measured values and sigmas); components with
// sigma 0 are held constant.
void AddPosePriors(const std::vector<CalibrationPosition>& positions, ParameterBlocks* p, ceres::Problem* problem) {
  for (size_t n = 0; n < positions.size(); ++n) {
    const auto& position = positions[n];
    const double measured[4] = {position.x_mm, position.y_mm, position.z_mm, position.yaw_deg / kDegreesPerRadian};
    const double sigma[4] = {position.sigma_xy_mm, position.sigma_xy_mm, position.sigma_z_mm,
                             position.sigma_yaw_deg / kDegreesPerRadian};
    std::vector<int> fixed;
    for (int k = 0; k < 4; ++k)
      if (!(sigma[k] > 0)) fixed.push_back(k);
    double* pose = p->pose(n);
    if (fixed.size() == 4) {
      problem->SetParameterBlockConstant(pose);
      continue;
    }
    problem->AddResidualBlock(GaussianPrior<4>::Create(measured, sigma), nullptr, pose);
    if (!fixed.empty()) problem->SetManifold(pose, new ceres::SubsetManifold(4, fixed));
  }
}

// Priors on the emitters (site.toml `emitter_prior`): uniform within their
// tolerance, as a Gaussian of the same sigma (t / sqrt 3).
void AddEmitterPriors(const Site& site, ParameterBlocks* p, ceres::Problem* problem) {
  if (!site.emitter_prior || site.fix_emitters) return;
  for (auto& [id, b] : p->emitters) {
    const double s = b.site->tolerance_mm / std::sqrt(3.0);
    const double sxy[2] = {s, s};
    problem->AddResidualBlock(GaussianPrior<2>::Create(b.site->xyz_mm, sxy), nullptr, b.xy);
    if (!site.common_emitter_height)
      problem->AddResidualBlock(GaussianPrior<1>::Create(&b.site->xyz_mm[2], &s), nullptr, b.z);
  }
  if (site.common_emitter_height) {
    const double s = p->min_tolerance_mm / std::sqrt(3.0);
    const double measured = *p->common_z;
    problem->AddResidualBlock(GaussianPrior<1>::Create(&measured, &s), nullptr, p->common_z);
  }
}

// Bounds: the site's box around the nominal lens and zero misalignment, the
// emitters within their tolerance (held constant with `fix_emitters`). Also
// the box the multi-start draws its starts from.
std::vector<Bound> SetBounds(const Site& site, ParameterBlocks* p, ceres::Problem* problem) {
  const double mb = site.misalignment_bound_deg / kDegreesPerRadian;
  std::vector<Bound> bounds = {
      {"f_mm", p->lens, 0, site.f_min_mm, site.f_max_mm},
      {"cx_mm", p->lens, 1, -site.center_bound_mm, site.center_bound_mm},
      {"cy_mm", p->lens, 2, -site.center_bound_mm, site.center_bound_mm},
      {"k1_per_mm2", p->lens, 3, -site.k1_bound_per_mm2, site.k1_bound_per_mm2},
      {"alpha_deg", p->mis, 0, -mb, mb},
      {"beta_deg", p->mis, 1, -mb, mb},
      {"gamma_deg", p->mis, 2, -mb, mb}};
  if (site.fit_k2) bounds.push_back({"k2_per_mm4", p->k2, 0, -site.k2_bound_per_mm4, site.k2_bound_per_mm4});
  if (site.fix_emitters) {
    for (auto& [id, b] : p->emitters) {
      problem->SetParameterBlockConstant(b.xy);
      problem->SetParameterBlockConstant(b.z);
    }
  } else {
    for (auto& [id, b] : p->emitters) {
      const double t = b.site->tolerance_mm;
      bounds.push_back({"emitter " + id + " x_mm", b.xy, 0, b.site->xyz_mm[0] - t, b.site->xyz_mm[0] + t});
      bounds.push_back({"emitter " + id + " y_mm", b.xy, 1, b.site->xyz_mm[1] - t, b.site->xyz_mm[1] + t});
    }
    if (site.common_emitter_height) {
      const double t = p->min_tolerance_mm;
      bounds.push_back({"common emitter z_mm", p->common_z, 0, *p->common_z - t, *p->common_z + t});
    } else {
      for (auto& [id, b] : p->emitters)
        bounds.push_back({"emitter " + id + " z_mm", b.z, 0, b.site->xyz_mm[2] - b.site->tolerance_mm,
                          b.site->xyz_mm[2] + b.site->tolerance_mm});
    }
  }
  for (const auto& b : bounds) {
    problem->SetParameterLowerBound(b.block, b.index, b.lower);
    problem->SetParameterUpperBound(b.block, b.index, b.upper);
  }
  return bounds;
}

// LM with DENSE_QR (a few dozen parameters), tight tolerances, one thread.
ceres::Solver::Options SetSolverOptions() {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  return options;
}

// Multi-start: the nominal start plus random starts inside the bounded box
// (seeded by site.toml `seed`), each from the measured poses; leaves the best
// solution in the blocks and records every start's cost in `result`.
void SolveMultiStart(const Site& site, const std::vector<Bound>& bounds, const std::string& obs_path,
                     const std::function<void(int)>& start_done, ParameterBlocks* p, ceres::Problem* problem,
                     WeakCalibrationResult* result) {
  const ceres::Solver::Options options = SetSolverOptions();
  std::mt19937 rng(site.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> start_values(bounds.size());
  for (size_t k = 0; k < bounds.size(); ++k) start_values[k] = bounds[k].block[bounds[k].index];
  const std::vector<double> initial_poses = p->SavePoses();

  double best_cost = 1e300;
  std::vector<double> best_values;
  std::vector<double> best_poses;
  for (int s = 0; s < site.starts; ++s) {
    for (size_t k = 0; k < bounds.size(); ++k) {
      const Bound& b = bounds[k];
      const double centre = start_values[k], half = 0.5 * (b.upper - b.lower);
      b.block[b.index] = s == 0 ? centre : std::clamp(centre + 0.5 * half * unit(rng), b.lower, b.upper);
    }
    p->RestorePoses(initial_poses);
    ceres::Solver::Summary summary;
    ceres::Solve(options, problem, &summary);
    const double cost = summary.IsSolutionUsable() ? summary.final_cost : 1e300;
    result->start_costs.push_back(cost);
    if (cost < best_cost) {
      best_cost = cost;
      result->best_start = s;
      best_values.clear();
      for (const auto& b : bounds) best_values.push_back(b.block[b.index]);
      best_poses = p->SavePoses();
    }
    if (start_done) start_done(s + 1);
  }
  if (best_values.empty()) throw Error(obs_path, "calibration failed: no start gave a usable solution");
  for (size_t k = 0; k < bounds.size(); ++k) bounds[k].block[bounds[k].index] = best_values[k];
  p->RestorePoses(best_poses);
}

// The estimates: lens, misalignment, poses, and the receiver plane's height.
void ReadEstimates(const Site& site, const std::vector<CalibrationPosition>& positions, const ParameterBlocks& p,
                   WeakCalibrationResult* result) {
  Calibration& c = result->calibration;
  c.intrinsics = {p.lens[0], p.lens[1], p.lens[2], p.lens[3], p.k2[0]};
  c.misalignment = {p.mis[0], p.mis[1], p.mis[2]};
  c.impact_sigma_mm = site.impact_sigma_mm;
  c.psd_length_x_mm = site.psd_size_x_mm;
  c.psd_length_y_mm = site.psd_size_y_mm;
  c.walls = site.walls;
  double z_sum = 0;
  for (size_t n = 0; n < positions.size(); ++n) {
    const double* pose = p.pose(n);
    z_sum += pose[2];
    result->poses.push_back({positions[n].name, pose[0], pose[1], pose[2], pose[3] * kDegreesPerRadian});
  }
  c.plane_z_mm = z_sum / positions.size();
}

// Statistics: reprojection RMS over the impact residuals only (unweighted,
// micrometres).
double ReprojectionRmsUm(const std::vector<CalibrationPosition>& positions, const ParameterBlocks& p,
                         const Calibration& c, int impact_count) {
  double sum = 0;
  for (size_t n = 0; n < positions.size(); ++n)
    for (const auto& i : positions[n].impacts) {
      const EmitterBlocks& b = p.emitters.at(i.emitter);
      const double e[3] = {b.xy[0], b.xy[1], *b.z};
      const double* q = p.pose(n);
      const geometry::Pose<double> pose{q[0], q[1], q[2], q[3], 0, 0};
      double xp = 0, yp = 0, xc, yc;
      geometry::ProjectToPsdUndistorted(c.intrinsics, c.misalignment, pose, e, &xp, &yp);
      geometry::UndistortImpact(c.intrinsics, i.x_mm, i.y_mm, &xc, &yc);
      sum += (xp - xc) * (xp - xc) + (yp - yc) * (yp - yc);
    }
  return 1000.0 * std::sqrt(sum / (2.0 * impact_count));
}

// Statistics: a warning for every parameter on its bound.
void WarnOnBounds(const std::vector<Bound>& bounds, Calibration* c) {
  for (const auto& b : bounds) {
    const double v = b.block[b.index], tol = 1e-6 * (b.upper - b.lower);
    if (v - b.lower < tol || b.upper - v < tol)
      c->warnings.push_back(b.name + " sits on its bound (" + (v - b.lower < tol ? "lower" : "upper") + ")");
  }
}

// Statistics: the condition number of J^T J over the free parameters, columns
// normalised (a warning above 1e8).
void CheckConditioning(ceres::Problem* problem, WeakCalibrationResult* result) {
  std::vector<double*> all_blocks, free_blocks;
  problem->GetParameterBlocks(&all_blocks);
  for (double* b : all_blocks)
    if (!problem->IsParameterBlockConstant(b)) free_blocks.push_back(b);
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = free_blocks;
  ceres::CRSMatrix crs;
  problem->Evaluate(eval, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(crs.num_cols, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int a = crs.rows[r]; a < crs.rows[r + 1]; ++a)
      for (int b = crs.rows[r]; b < crs.rows[r + 1]; ++b) jtj(crs.cols[a], crs.cols[b]) += crs.values[a] * crs.values[b];
  const Eigen::VectorXd d = jtj.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * jtj * d.asDiagonal();
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled).eigenvalues();
  result->scaled_condition_number = ev(0) > 0 ? std::sqrt(ev(ev.size() - 1) / ev(0)) : INFINITY;
  if (!(result->scaled_condition_number < 1e8)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "ill-conditioned: scaled condition number %.3g (some parameters are not separable from these data)",
                  result->scaled_condition_number);
    result->calibration.warnings.push_back(text);
  }
}

// Covariance: 1-sigma of the model parameters from ceres::Covariance (the
// impact residuals are already whitened), and the emitters' estimates.
void AddCovariance(const Site& site, ParameterBlocks* p, ceres::Problem* problem, Calibration* c) {
  ceres::Covariance::Options copt;
  // SPARSE_QR: fails (-> warning) if the Jacobian is rank deficient. (DENSE_SVD
  // trips AddressSanitizer inside Debian's libceres: mixed Eigen allocators.)
  copt.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(copt);
  std::vector<std::pair<const double*, const double*>> blocks = {{p->lens, p->lens}, {p->mis, p->mis}};
  if (site.fit_k2) blocks.push_back({p->k2, p->k2});
  if (!site.fix_emitters) {
    for (auto& [id, b] : p->emitters) blocks.push_back({b.xy, b.xy});
    if (site.common_emitter_height) blocks.push_back({p->common_z, p->common_z});
    else
      for (auto& [id, b] : p->emitters) blocks.push_back({b.z, b.z});
  }
  if (!covariance.Compute(blocks, problem)) {
    c->warnings.push_back("ill-conditioned: ceres::Covariance failed, no uncertainties");
    for (auto& [id, b] : p->emitters) c->emitters.push_back({id, {b.xy[0], b.xy[1], *b.z}});
    return;
  }
  double cl[16], cm[9], ck2 = 0, cxy[4], cz;
  covariance.GetCovarianceBlock(p->lens, p->lens, cl);
  covariance.GetCovarianceBlock(p->mis, p->mis, cm);
  if (site.fit_k2) covariance.GetCovarianceBlock(p->k2, p->k2, &ck2);
  c->sigma_f_mm = std::sqrt(cl[0]);
  c->sigma_cx_mm = std::sqrt(cl[5]);
  c->sigma_cy_mm = std::sqrt(cl[10]);
  c->sigma_k1 = std::sqrt(cl[15]);
  c->sigma_k2 = std::sqrt(ck2);
  c->sigma_alpha_deg = std::sqrt(cm[0]) * kDegreesPerRadian;
  c->sigma_beta_deg = std::sqrt(cm[4]) * kDegreesPerRadian;
  c->sigma_gamma_deg = std::sqrt(cm[8]) * kDegreesPerRadian;
  for (auto& [id, b] : p->emitters) {
    EmitterPosition e{id, {b.xy[0], b.xy[1], *b.z}, {0, 0, 0}};
    if (const SiteEmitter* given = site.FindEmitter(id)) e.half_power_angle_deg = given->half_power_angle_deg;
    if (!site.fix_emitters) {
      covariance.GetCovarianceBlock(b.xy, b.xy, cxy);
      covariance.GetCovarianceBlock(b.z, b.z, &cz);
      e.sigma_mm[0] = std::sqrt(cxy[0]);
      e.sigma_mm[1] = std::sqrt(cxy[3]);
      e.sigma_mm[2] = std::sqrt(cz);
    }
    c->emitters.push_back(e);
  }
  // The joint covariance of every estimated parameter (file units), for
  // locate: its cross terms matter (a common shift of the emitters and a
  // misalignment nearly cancel in a fix, not in their sigmas).
  struct Column {
    const double* block;
    int size;
    std::vector<std::string> names;
    double scale;  // internal unit -> file unit
  };
  std::vector<Column> columns = {{p->lens, 4, {"f_mm", "cx_mm", "cy_mm", "k1_per_mm2"}, 1.0},
                                 {p->mis, 3, {"alpha_deg", "beta_deg", "gamma_deg"}, kDegreesPerRadian}};
  if (site.fit_k2) columns.push_back({p->k2, 1, {"k2_per_mm4"}, 1.0});
  if (!site.fix_emitters) {
    for (auto& [id, b] : p->emitters) columns.push_back({b.xy, 2, {"emitter." + id + ".x_mm", "emitter." + id + ".y_mm"}, 1.0});
    if (site.common_emitter_height) columns.push_back({p->common_z, 1, {"emitters.z_mm"}, 1.0});
    else
      for (auto& [id, b] : p->emitters) columns.push_back({b.z, 1, {"emitter." + id + ".z_mm"}, 1.0});
  }
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < columns.size(); ++i)
    for (size_t j = i; j < columns.size(); ++j) pairs.push_back({columns[i].block, columns[j].block});
  ceres::Covariance joint(copt);
  if (!joint.Compute(pairs, problem)) return;  // the blocks' own covariances above succeeded: keep the sigmas
  std::vector<const double*> blocks_in_order;
  std::vector<double> scale;
  for (const Column& col : columns) {
    blocks_in_order.push_back(col.block);
    for (const std::string& n : col.names) {
      c->covariance_parameters.push_back(n);
      scale.push_back(col.scale);
    }
  }
  const size_t m = scale.size();
  c->covariance.assign(m * m, 0.0);
  if (!joint.GetCovarianceMatrix(blocks_in_order, c->covariance.data())) {
    c->covariance_parameters.clear();
    c->covariance.clear();
    return;
  }
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < m; ++j) c->covariance[i * m + j] *= scale[i] * scale[j];
}

}  // namespace

WeakCalibrationResult CalibrateWeak(const Site& site, const std::vector<CalibrationPosition>& positions,
                                    const std::string& obs_path, const std::function<void(int)>& start_done) {
  CheckGeometry(site, positions, obs_path);

  // The problem: blocks, residuals, priors, bounds.
  ParameterBlocks p;
  BuildParameterBlocks(site, positions, &p);
  ceres::Problem problem;
  const int impact_count = AddImpactResiduals(site, positions, &p, &problem);
  AddPosePriors(positions, &p, &problem);
  AddEmitterPriors(site, &p, &problem);
  if (!site.fit_k2) problem.SetParameterBlockConstant(p.k2);
  const std::vector<Bound> bounds = SetBounds(site, &p, &problem);
  const int free_model = static_cast<int>(bounds.size());
  if (2 * impact_count < free_model) {
    throw Error(obs_path, std::to_string(2 * impact_count) + " impact equations for " + std::to_string(free_model) +
                              " calibration parameters: take more positions or emitters");
  }

  // The solve, then what it found and how well.
  WeakCalibrationResult result;
  SolveMultiStart(site, bounds, obs_path, start_done, &p, &problem, &result);
  ReadEstimates(site, positions, p, &result);
  Calibration& c = result.calibration;
  c.reprojection_rms_um = ReprojectionRmsUm(positions, p, c, impact_count);
  WarnOnBounds(bounds, &c);
  CheckConditioning(&problem, &result);
  AddCovariance(site, &p, &problem, &c);
  return result;
}

}  // namespace vlp::calib
