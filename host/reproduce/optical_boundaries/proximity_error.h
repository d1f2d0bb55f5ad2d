// Algorithm 1 of the optical-boundaries paper (Section 4.4): the mean error
// of overlap-based proximity positioning (MLEM) in a room as a function of
// the LEDs' beam radius. A point covered by LED beams (distance <= radius)
// is placed at the centroid of the LEDs that cover it (one LED: that LED,
// an overlap: between them), an uncovered point at the room's centre.
#pragma once

#include <cstdint>
#include <vector>

namespace vlp::reproduce::optical_boundaries {

struct Led {
  double x_mm, y_mm;
};

// nx x ny LEDs at the centres of a uniform grid of the room: the paper's
// progression 1 (1x1), 2 (2x1), 8 (4x2), 32 (8x4)... replaces each LED's
// cell by four.
std::vector<Led> GridLayout(int nx, int ny, double room_x_mm, double room_y_mm);

struct ErrorCurve {
  double radius_step_mm = 0;
  std::vector<double> mean_error_mm;  // [b]: beam radius (b + 1) * radius_step_mm
  double min_error_mm = 0;
  double best_radius_mm = 0;
};

// `points` uniform random receiver positions (seeded, reproducible), beam
// radii radius_step_mm, 2 radius_step_mm, ... up to max_radius_mm.
ErrorCurve ProximityError(const std::vector<Led>& leds, double room_x_mm, double room_y_mm, int points,
                          double radius_step_mm, double max_radius_mm, uint64_t seed);

}  // namespace vlp::reproduce::optical_boundaries
