// Optical channel emitter -> PSD for one receiver pose: the line-of-sight spot
// (Lambertian gain, eq. 1 of the optical-boundaries paper, through the lens
// model of vlp_geometry) and, optionally, one diffuse (Lambertian, m = 1)
// reflection off a rectangular wall split into patches, each patch a
// secondary source whose spot lands where the lens images the patch.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "vlp/geometry/receiver_parameters.h"
#include "vlp/sim/emitter.h"
#include "vlp/sim/receiver.h"

namespace vlp::sim {

struct Wall {
  std::array<double, 3> corner_mm{0, 0, 0};
  std::array<double, 3> edge_u_mm{1000, 0, 0};
  std::array<double, 3> edge_v_mm{0, 0, 1000};
  double reflectance = 0.5;
  int patches_u = 20;
  int patches_v = 20;
};

struct LosGeometry {
  bool visible = false;  // in front of the lens, inside the FoV, spot on the PSD
  double x_mm = 0.0, y_mm = 0.0;
  double incidence_deg = 0.0;
  double irradiance_deg = 0.0;
  double gain = 0.0;  // H of eq. 1 (dimensionless)
};

LosGeometry LineOfSight(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose);

// The LOS spot, if visible (none for a dark emitter).
std::optional<Spot> DirectSpot(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose);
// The wall patches' spots (none without a wall or for a dark emitter).
std::vector<Spot> WallSpots(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose,
                            const std::optional<Wall>& wall);
// Every spot of the emitter on the PSD: LOS first (if visible), then the wall's.
std::vector<Spot> Spots(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose,
                        const std::optional<Wall>& wall);

}  // namespace vlp::sim
