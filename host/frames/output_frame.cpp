#include "vlp/frames/output_frame.h"

#include <cmath>

namespace vlp::frames {

bool ToOutputFrame(const FrameSetup& frames, const geometry::Pose<double>& sensor_in_site,
                   const PoseCovariance& covariance, PoseWithCovariance* out, std::string* why) {
  *out = PropagatePose([&frames](const auto& p) { return BodyPoseInOutput(frames, p); }, sensor_in_site,
                       covariance);
  const auto& q = out->pose;
  if (!(std::cos(q.pitch_rad) > 1e-6)) {
    *why = "the body's pitch is ±90 deg in the output frame: its yaw and roll are undefined (frames.toml [mount])";
    return false;
  }
  for (const double v : {q.x_mm, q.y_mm, q.z_mm, q.yaw_rad, q.roll_rad, q.pitch_rad}) {
    if (!std::isfinite(v)) {
      *why = "the body pose in the output frame is not finite";
      return false;
    }
  }
  return true;
}

}  // namespace vlp::frames
