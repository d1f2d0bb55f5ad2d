// Optical channel emitter -> PSD for one receiver pose, in the simulator's
// units (W, the scenario's emitter and receiver): the line-of-sight spot and,
// optionally, one diffuse wall's spots, both from vlp_optics.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "vlp/geometry/receiver_parameters.h"
#include "vlp/optics/wall_reflection.h"
#include "vlp/sim/emitter.h"
#include "vlp/sim/receiver.h"

namespace vlp::sim {

// The wall panel of vlp_optics (scenario.toml [wall]).
using Wall = optics::WallPanel;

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
