#include "proximity_error.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace vlp::reproduce::optical_boundaries {

std::vector<Led> GridLayout(int nx, int ny, double room_x_mm, double room_y_mm) {
  std::vector<Led> leds;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) leds.push_back({(i + 0.5) * room_x_mm / nx, (j + 0.5) * room_y_mm / ny});
  }
  return leds;
}

ErrorCurve ProximityError(const std::vector<Led>& leds, double room_x_mm, double room_y_mm, int points,
                          double radius_step_mm, double max_radius_mm, uint64_t seed) {
  const size_t bins = static_cast<size_t>(std::floor(max_radius_mm / radius_step_mm + 1e-9));
  // The estimate only changes where the radius passes an LED's distance, so
  // each point adds a constant error over ranges of bins: a difference array.
  std::vector<double> delta(bins + 1, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, room_x_mm), uy(0.0, room_y_mm);
  std::vector<std::pair<double, size_t>> near;  // (distance, LED) within the largest radius
  for (int p = 0; p < points; ++p) {
    const double x = ux(rng), y = uy(rng);
    near.clear();
    for (size_t i = 0; i < leds.size(); ++i) {
      const double d = std::hypot(leds[i].x_mm - x, leds[i].y_mm - y);
      if (d <= max_radius_mm) near.push_back({d, i});
    }
    std::sort(near.begin(), near.end());
    // Bin b (radius (b+1) step) covers the LEDs with d <= (b+1) step.
    auto first_bin = [&](double d) {
      const double b = std::ceil(d / radius_step_mm - 1e-12) - 1;
      return static_cast<size_t>(std::clamp(b, 0.0, static_cast<double>(bins)));
    };
    double estimate_x = room_x_mm / 2, estimate_y = room_y_mm / 2, sum_x = 0, sum_y = 0;
    size_t from = 0;
    for (size_t k = 0; k <= near.size(); ++k) {
      const size_t to = k < near.size() ? first_bin(near[k].first) : bins;
      if (to > from) {
        const double e = std::hypot(estimate_x - x, estimate_y - y);
        delta[from] += e;
        delta[to] -= e;
        from = to;
      }
      if (k < near.size()) {
        sum_x += leds[near[k].second].x_mm;
        sum_y += leds[near[k].second].y_mm;
        estimate_x = sum_x / static_cast<double>(k + 1);
        estimate_y = sum_y / static_cast<double>(k + 1);
      }
    }
  }
  ErrorCurve curve;
  curve.radius_step_mm = radius_step_mm;
  curve.mean_error_mm.resize(bins);
  double running = 0;
  curve.min_error_mm = INFINITY;
  for (size_t b = 0; b < bins; ++b) {
    running += delta[b];
    curve.mean_error_mm[b] = running / points;
    if (curve.mean_error_mm[b] < curve.min_error_mm) {
      curve.min_error_mm = curve.mean_error_mm[b];
      curve.best_radius_mm = (b + 1) * radius_step_mm;
    }
  }
  return curve;
}

}  // namespace vlp::reproduce::optical_boundaries
