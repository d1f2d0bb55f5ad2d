#include "vlp/frames/enu_ned.h"

namespace vlp::frames {

PoseWithCovariance SwapEnuNed(const geometry::Pose<double>& pose, const PoseCovariance& covariance) {
  return PropagatePose([](const auto& p) { return SwapEnuNedPose(p); }, pose, covariance);
}

}  // namespace vlp::frames
