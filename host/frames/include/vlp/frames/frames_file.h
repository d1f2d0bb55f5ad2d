// frames.toml (docs/frames.md): the output frame (ENU or NED, its origin and
// yaw in the site frame of the calibration), the sensor's mounting on the
// robot body (lever arm and rotation), an optional geodetic origin (recorded
// only). Read through TomlDocument/TomlTable: every problem is one line
// `FILE:LINE: [table] key: problem`.
#pragma once

#include <optional>
#include <string>

namespace vlp {
class TomlDocument;
}

namespace vlp::frames {

// The output frame's axes, and with them the body's: ENU with a FLU body
// (x forward, y left, z up), NED with a FRD body (x forward, y right, z down).
enum class Axes { kEnu, kNed };

const char* AxesName(Axes axes);  // "enu" | "ned"

struct OutputFrame {
  Axes axes = Axes::kEnu;
  double origin_site_mm[3] = {0, 0, 0};  // the output frame's origin, site frame
  // Rotation about the vertical from the site axes to the output frame's
  // east/north axes, counter-clockwise seen from above: east = site x rotated
  // by yaw, north = east rotated by +90°.
  double yaw_rad = 0;
};

// The sensor/lens frame (the pose `vlp locate` solves for) in the robot body
// frame, always given in the FLU body (x forward, y left, z up):
// R_body_from_sensor = Rz(yaw)·Ry(pitch)·Rx(roll), sensor origin at lever_arm_mm.
struct Mount {
  double lever_arm_mm[3] = {0, 0, 0};
  double yaw_rad = 0, roll_rad = 0, pitch_rad = 0;
};

// Where the output frame's origin is on the Earth, for users who convert to
// latitude/longitude themselves (or hand it to an autopilot); vlp prints no
// lat/lon (docs/frames.md says why).
struct Geodetic {
  double lat_deg = 0, lon_deg = 0, alt_m = 0;
};

struct FrameSetup {
  OutputFrame output;
  Mount mount;
  std::optional<Geodetic> geodetic;
};

FrameSetup ReadFrames(const std::string& path);
FrameSetup ReadFrames(const TomlDocument& doc);

}  // namespace vlp::frames
