// bench-locate: throughput of 2-emitter fixes (closed form + ceres::TinySolver
// refinement, as `vlp locate` does), single thread, against a peer that
// refines the same closed-form guess with a full ceres::Problem/Solve.
// Prints a table; target >= 100 000 fixes/s per core.
#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "vlp/locate/locate.h"

namespace {

using vlp::locate::EmitterObservation;
using vlp::locate::HeightMode;

struct Case {
  EmitterObservation a, b;
  double x, y;
};

std::vector<Case> MakeCases(const vlp::locate::ReceiverModel& m, int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> xy(-500, 500), yaw(-3.1, 3.1);
  std::normal_distribution<double> noise(0, 0.002);
  std::vector<Case> cases;
  while (static_cast<int>(cases.size()) < n) {
    const vlp::geometry::Pose<double> pose{xy(rng), xy(rng), 100.0, yaw(rng), 0, 0};
    Case c{{{0, 0, 2900}, 0, 0, 0, 0}, {{600, 600, 2900}, 0, 0, 0, 0}, pose.x_mm, pose.y_mm};
    if (!vlp::geometry::ProjectToPsd(m.intrinsics, m.misalignment, pose, c.a.emitter_mm, &c.a.x_mm, &c.a.y_mm) ||
        !vlp::geometry::ProjectToPsd(m.intrinsics, m.misalignment, pose, c.b.emitter_mm, &c.b.x_mm, &c.b.y_mm))
      continue;
    c.a.x_mm += noise(rng), c.a.y_mm += noise(rng), c.b.x_mm += noise(rng), c.b.y_mm += noise(rng);
    cases.push_back(c);
  }
  return cases;
}

// Peer: the same closed-form guess refined by ceres::Solve (DENSE_QR).
vlp::geometry::Pose<double> CeresProblemFix(const vlp::locate::ReceiverModel& m, EmitterObservation a,
                                            EmitterObservation b, double height) {
  vlp::locate::LocateOptions o;
  o.height_mm = height;
  vlp::locate::Fix guess = vlp::locate::LocateTwoEmitters(m, a, b, o);  // includes its own refinement
  vlp::geometry::UndistortImpact(m.intrinsics, a.x_mm, a.y_mm, &a.xu_mm, &a.yu_mm);
  vlp::geometry::UndistortImpact(m.intrinsics, b.x_mm, b.y_mm, &b.xu_mm, &b.yu_mm);
  const EmitterObservation obs[2] = {a, b};
  using Functor = vlp::locate::PoseResidual<4, 3>;
  double p[3] = {guess.pose.x_mm + 1.0, guess.pose.y_mm - 1.0, guess.pose.yaw_rad + 1e-3};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Functor, 4, 3>(new Functor(m, obs, 2, height, 0.0)), nullptr, p);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {p[0], p[1], height, p[2], 0, 0};
}

template <class F>
double FixesPerSecond(int n, F&& fix, double* mean_error) {
  const auto t0 = std::chrono::steady_clock::now();
  double error = 0;
  for (int i = 0; i < n; ++i) error += fix(i);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *mean_error = error / n;
  return n / s;
}

}  // namespace

int main() {
  vlp::locate::ReceiverModel m;
  m.intrinsics = {8.12, 0.08, -0.05, 1.2e-3, 0.0};
  m.misalignment = {0.0087, -0.0122, 0.0052};
  const int n = 200000, n_peer = 20000;
  const std::vector<Case> cases = MakeCases(m, n);
  vlp::locate::LocateOptions known, computed;
  known.height_mm = 100.0;
  computed.height_mode = HeightMode::kComputed;
  double e_known, e_computed, e_peer;
  const double r_known = FixesPerSecond(n, [&](int i) {
    const auto f = vlp::locate::LocateTwoEmitters(m, cases[i].a, cases[i].b, known);
    return std::hypot(f.pose.x_mm - cases[i].x, f.pose.y_mm - cases[i].y);
  }, &e_known);
  const double r_computed = FixesPerSecond(n, [&](int i) {
    const auto f = vlp::locate::LocateTwoEmitters(m, cases[i].a, cases[i].b, computed);
    return std::hypot(f.pose.x_mm - cases[i].x, f.pose.y_mm - cases[i].y);
  }, &e_computed);
  const double r_peer = FixesPerSecond(n_peer, [&](int i) {
    const auto p = CeresProblemFix(m, cases[i].a, cases[i].b, 100.0);
    return std::hypot(p.x_mm - cases[i].x, p.y_mm - cases[i].y);
  }, &e_peer);
  std::printf("bench-locate: 2-emitter fixes, 1 thread, impact noise 2 um (target >= 100000 fixes/s)\n");
  std::printf("%-44s %14s %10s %14s\n", "method", "fixes/s", "us/fix", "mean err (mm)");
  std::printf("%-44s %14.0f %10.2f %14.4f\n", "vlp locate, height known (TinySolver)", r_known, 1e6 / r_known, e_known);
  std::printf("%-44s %14.0f %10.2f %14.4f\n", "vlp locate, height computed (TinySolver)", r_computed, 1e6 / r_computed,
              e_computed);
  std::printf("%-44s %14.0f %10.2f %14.4f\n", "peer: guess + ceres::Solve (DENSE_QR)", r_peer, 1e6 / r_peer, e_peer);
  std::printf("target %s\n", std::min(r_known, r_computed) >= 100000 ? "met" : "NOT met");
  return 0;
}
