// What a located window becomes in MAVLink (docs/mavlink.md): the pose in
// MAVLink's local frame (z down) with the body in FRD, its covariance as the
// 21-element upper triangle, the capture time and the quality.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>

#include "vlp/frames/frames_file.h"
#include "vlp/geometry/receiver_parameters.h"
#include "vlp/live/fix_sink.h"

namespace vlp::mavlink {

// A pose in ENU axes with the body FLU (the site frame, or a --frames output
// frame with axes = "enu") is turned into MAVLink's z-down local frame with
// the body FRD by frames::SwapEnuNed (x = y, y = x, z = -z; yaw' = pi/2 - yaw,
// pitch' = -pitch, roll' = roll; the covariance through its Jacobian); a
// pose already NED/FRD (--frames with axes = "ned") is sent as it is.

// Index of (row, col), row <= col, in MAVLink's row-major upper triangle of a 6x6 matrix.
constexpr size_t UpperTriangleIndex(size_t row, size_t col) { return row * 6 - row * (row - 1) / 2 + (col - row); }

// A 6x6 covariance in our order (x, y, z, yaw, roll, pitch; mm, rad) as
// MAVLink's pose covariance (x, y, z, roll, pitch, yaw; m, rad): 21 floats,
// row-major upper triangle. Unknown (a non-finite entry, or no variance of x
// and y at all): every element NaN (MAVLink: "NaN first element").
std::array<float, 21> MavlinkPoseCovariance(const Eigen::Matrix<double, 6, 6>& covariance);

// w, x, y, z of R = Rz(yaw)·Ry(pitch)·Rx(roll), w >= 0 (MAVLink's q: body to local frame).
std::array<float, 4> QuaternionFromEuler(double roll_rad, double pitch_rad, double yaw_rad);

struct PoseMessage {
  uint64_t time_usec = 0;         // middle of the window's capture interval, CLOCK_REALTIME us
  bool capture_time = false;      // false: the window had no capture stamp, time_usec is the send time
  float x = 0, y = 0, z = 0;      // m: north, east, down (local frame)
  float roll = 0, pitch = 0, yaw = 0;  // rad, body FRD in the local frame
  std::array<float, 4> q{};       // w, x, y, z
  std::array<float, 21> covariance{};
  int8_t quality = 0;             // Fix::quality, 0..100
};

// (start + end) / 2 in us, rounded down.
uint64_t CaptureMidpointUsec(const live::CaptureStamp& stamp);

// False for a window without a position (nothing is sent). now_ns: CLOCK_REALTIME, used when the
// window has no capture stamp. axes: those of the fix's pose (LiveOptions::frames; ENU without).
bool MakePoseMessage(const live::LiveFix& fix, int64_t now_ns, PoseMessage* message,
                     frames::Axes axes = frames::Axes::kEnu);

}  // namespace vlp::mavlink
