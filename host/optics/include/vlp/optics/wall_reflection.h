// A diffuse (Lambertian, m = 1) wall panel as a set of secondary sources:
// the panel is split into patches, each lit by the emitter (eq. 1 with the
// patch as the receiving area) and re-emitting reflectance times that power;
// each patch's spot lands where the lens images the patch. The PSD sums the
// spots' anode currents, so an emitter's measured impact point (eqs. 1-2) is
// not its direct spot. The simulator makes captures with this model, and
// `vlp locate` removes the shift it predicts (docs/geometry.md "Walls").
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "vlp/geometry/receiver_parameters.h"

namespace vlp::optics {

using Vec3 = std::array<double, 3>;

struct LambertianSource {
  Vec3 position_mm{0, 0, 3000};
  Vec3 normal{0, 0, -1};  // beam axis (need not be unit)
  double half_power_angle_deg = 60.0;
};

struct WallPanel {
  Vec3 corner_mm{0, 0, 0};
  Vec3 edge_u_mm{1000, 0, 0};
  Vec3 edge_v_mm{0, 0, 1000};
  double reflectance = 0.5;
  double reflectance_sigma = 0.0;  // 1-sigma of `reflectance` as known to locate (0: exact)
  int patches_u = 20;
  int patches_v = 20;
};

// The receiver as the light sees it: lens, PSD misalignment and active area,
// and the collecting area A of eq. 1.
struct Optics {
  geometry::ReceiverIntrinsics<double> intrinsics{8.0, 0.0, 0.0, 0.0, 0.0};
  geometry::Misalignment<double> misalignment{0.0, 0.0, 0.0};
  double psd_length_x_mm = 9.0;
  double psd_length_y_mm = 9.0;
  double aperture_area_mm2 = 28.0;
};

// A spot on the PSD; gain: received over emitted optical power.
struct Spot {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double gain = 0.0;
};

double AngleBetweenRad(const Vec3& a, const Vec3& b);
bool OnPsd(double x_mm, double y_mm, double length_x_mm, double length_y_mm);

// Where a world point images on the PSD, with its incidence angle and
// distance; false if it is behind the lens or images off the active area.
bool ImageOnPsd(const Optics& rx, const geometry::Pose<double>& pose, const Vec3& p_world, double* x_mm,
                double* y_mm, double* incidence_rad, double* distance_mm);

// The line-of-sight spot, if it lands on the PSD with a positive gain.
std::optional<Spot> DirectSpot(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose);
// The panel's patches' spots (those on the PSD with a positive gain).
std::vector<Spot> WallSpots(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose,
                            const WallPanel& wall);

// What the walls do to the emitter's impact point: eqs. (1)-(2) of the
// direct spot's and the walls' spots' anode currents summed, minus the direct
// spot alone.
struct ReflectionShift {
  bool valid = false;             // the direct spot is on the PSD
  double dx_mm = 0.0, dy_mm = 0.0;
  double reflected_fraction = 0.0;  // the walls' share of the received power
  // d(shift)/d(reflectance) of each wall, per unit reflectance, summed with
  // its reflectance_sigma: the shift's 1-sigma from the reflectances'
  // uncertainty (first order, independent walls).
  double sigma_xx_mm2 = 0.0, sigma_xy_mm2 = 0.0, sigma_yy_mm2 = 0.0;
};
ReflectionShift WallShift(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose,
                          const std::vector<WallPanel>& walls);

}  // namespace vlp::optics
