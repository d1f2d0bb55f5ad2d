#include "vlp/mavlink/pose_message.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vlp::mavlink {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Our state order (x, y, z, yaw, roll, pitch).
enum State { kX, kY, kZ, kYaw, kRoll, kPitch };

double WrapPi(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace

void SwapSiteToNed(const geometry::Pose<double>& site, const Eigen::Matrix<double, 6, 6>& site_covariance,
                   geometry::Pose<double>* ned, Eigen::Matrix<double, 6, 6>* ned_covariance) {
  *ned = {site.y_mm, site.x_mm, -site.z_mm, WrapPi(kPi / 2 - site.yaw_rad), site.roll_rad, -site.pitch_rad};
  // d(ned)/d(site): a signed permutation.
  Eigen::Matrix<double, 6, 6> j = Eigen::Matrix<double, 6, 6>::Zero();
  j(kX, kY) = 1;
  j(kY, kX) = 1;
  j(kZ, kZ) = -1;
  j(kYaw, kYaw) = -1;
  j(kRoll, kRoll) = 1;
  j(kPitch, kPitch) = -1;
  *ned_covariance = j * site_covariance * j.transpose();
}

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

bool MakePoseMessage(const live::LiveFix& fix, int64_t now_ns, PoseMessage* m) {
  const locate::Fix& f = fix.fix.fix;
  if (!f.ok) return false;
  const geometry::Pose<double>& p = f.pose;
  if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm) || !std::isfinite(p.z_mm) || !std::isfinite(p.yaw_rad) ||
      !std::isfinite(p.roll_rad) || !std::isfinite(p.pitch_rad))
    return false;  // never a NaN position (a fix marked ok does not have one)
  geometry::Pose<double> ned;
  Eigen::Matrix<double, 6, 6> ned_covariance;
  SwapSiteToNed(p, f.covariance, &ned, &ned_covariance);
  m->capture_time = fix.stamp.kind != live::CaptureStamp::Kind::kNone;
  m->time_usec = m->capture_time ? CaptureMidpointUsec(fix.stamp) : static_cast<uint64_t>(std::max<int64_t>(now_ns, 0) / 1000);
  m->x = static_cast<float>(ned.x_mm * 1e-3);
  m->y = static_cast<float>(ned.y_mm * 1e-3);
  m->z = static_cast<float>(ned.z_mm * 1e-3);
  m->roll = static_cast<float>(ned.roll_rad);
  m->pitch = static_cast<float>(ned.pitch_rad);
  m->yaw = static_cast<float>(ned.yaw_rad);
  m->q = QuaternionFromEuler(ned.roll_rad, ned.pitch_rad, ned.yaw_rad);
  m->covariance = MavlinkPoseCovariance(ned_covariance);
  m->quality = static_cast<int8_t>(std::clamp(f.quality, 0, 100));
  return true;
}

}  // namespace vlp::mavlink
