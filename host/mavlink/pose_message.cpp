#include "vlp/mavlink/pose_message.h"

#include "vlp/frames/enu_ned.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vlp::mavlink {
namespace {

// Our state order (x, y, z, yaw, roll, pitch).
enum State { kX, kY, kZ, kYaw, kRoll, kPitch };

}  // namespace

std::array<float, 21> MavlinkPoseCovariance(const Eigen::Matrix<double, 6, 6>& c) {
  // MAVLink's state k is our state kFrom[k], in m (positions) and rad.
  constexpr State kFrom[6] = {kX, kY, kZ, kRoll, kPitch, kYaw};
  constexpr double kScale[6] = {1e-3, 1e-3, 1e-3, 1, 1, 1};
  std::array<float, 21> out;
  if (!c.allFinite() || (c(kX, kX) == 0 && c(kY, kY) == 0)) {
    out.fill(std::numeric_limits<float>::quiet_NaN());
    return out;
  }
  for (size_t r = 0; r < 6; ++r)
    for (size_t k = r; k < 6; ++k)
      out[UpperTriangleIndex(r, k)] = static_cast<float>(c(kFrom[r], kFrom[k]) * kScale[r] * kScale[k]);
  return out;
}

std::array<float, 4> QuaternionFromEuler(double roll_rad, double pitch_rad, double yaw_rad) {
  Eigen::Quaterniond q = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
}

uint64_t CaptureMidpointUsec(const live::CaptureStamp& stamp) {
  const int64_t mid = stamp.start_ns + (stamp.end_ns - stamp.start_ns) / 2;
  return mid > 0 ? static_cast<uint64_t>(mid / 1000) : 0;
}

bool MakePoseMessage(const live::LiveFix& fix, int64_t now_ns, PoseMessage* m, frames::Axes axes) {
  const locate::Fix& f = fix.fix.fix;
  // Only a position to use (ok, excluded:ID): an inconsistent fix's pose is
  // printed, flagged, in the CSV, but an autopilot takes what it is sent.
  if (!fix.fix.located()) return false;
  const geometry::Pose<double>& p = f.pose;
  if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm) || !std::isfinite(p.z_mm) || !std::isfinite(p.yaw_rad) ||
      !std::isfinite(p.roll_rad) || !std::isfinite(p.pitch_rad))
    return false;  // never a NaN position (a fix marked ok does not have one)
  const frames::PoseWithCovariance local = axes == frames::Axes::kNed ? frames::PoseWithCovariance{p, f.covariance}
                                                                       : frames::SwapEnuNed(p, f.covariance);
  const geometry::Pose<double>& ned = local.pose;
  m->capture_time = fix.stamp.kind != live::CaptureStamp::Kind::kNone;
  m->time_usec = m->capture_time ? CaptureMidpointUsec(fix.stamp) : static_cast<uint64_t>(std::max<int64_t>(now_ns, 0) / 1000);
  m->x = static_cast<float>(ned.x_mm * 1e-3);
  m->y = static_cast<float>(ned.y_mm * 1e-3);
  m->z = static_cast<float>(ned.z_mm * 1e-3);
  m->roll = static_cast<float>(ned.roll_rad);
  m->pitch = static_cast<float>(ned.pitch_rad);
  m->yaw = static_cast<float>(ned.yaw_rad);
  m->q = QuaternionFromEuler(ned.roll_rad, ned.pitch_rad, ned.yaw_rad);
  m->covariance = MavlinkPoseCovariance(local.covariance);
  m->quality = static_cast<int8_t>(std::clamp(f.quality, 0, 100));
  return true;
}

}  // namespace vlp::mavlink
