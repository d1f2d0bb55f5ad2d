// The MAVLink output's pieces: URL parsing, the covariance in MAVLink's
// order and units, the quaternion, and what a located window becomes (the
// ENU -> NED turn itself is frames::SwapEnuNed's, tested in tests/host/frames).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "vlp/common/error.h"
#include "vlp/mavlink/link_url.h"
#include "vlp/mavlink/pose_message.h"

namespace vlp::mavlink {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string UrlError(const std::string& text) {
  try {
    ParseLinkUrl(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LinkUrl, ParsesTheThreeForms) {
  LinkUrl u = ParseLinkUrl("udp:127.0.0.1:14550");
  EXPECT_EQ(u.kind, LinkUrl::Kind::kUdp);
  EXPECT_EQ(u.host, "127.0.0.1");
  EXPECT_EQ(u.port, 14550);
  u = ParseLinkUrl("udpout:localhost:1");
  EXPECT_EQ(u.kind, LinkUrl::Kind::kUdpOut);
  EXPECT_EQ(u.host, "localhost");
  EXPECT_EQ(u.port, 1);
  u = ParseLinkUrl("serial:/dev/ttyUSB0:921600");
  EXPECT_EQ(u.kind, LinkUrl::Kind::kSerial);
  EXPECT_EQ(u.device, "/dev/ttyUSB0");
  EXPECT_EQ(u.baud, 921600);
  // The last ':' separates the baud rate.
  u = ParseLinkUrl("serial:/dev/serial/by-id/usb-x:if00:57600");
  EXPECT_EQ(u.device, "/dev/serial/by-id/usb-x:if00");
  EXPECT_EQ(u.baud, 57600);
  EXPECT_EQ(u.text, "serial:/dev/serial/by-id/usb-x:if00:57600");
}

TEST(LinkUrl, RefusesOneLineNamingTheOption) {
  EXPECT_EQ(UrlError("tcp:127.0.0.1:5760"),
            "--mavlink: \"tcp:127.0.0.1:5760\": unknown link (one of udp:HOST:PORT, udpout:HOST:PORT or serial:DEV:BAUD)");
  EXPECT_EQ(UrlError(""), "--mavlink: \"\": unknown link (one of udp:HOST:PORT, udpout:HOST:PORT or serial:DEV:BAUD)");
  EXPECT_EQ(UrlError("udp:127.0.0.1"), "--mavlink: \"udp:127.0.0.1\": expected udp:HOST:PORT");
  EXPECT_EQ(UrlError("udpout"), "--mavlink: \"udpout\": expected udpout:HOST:PORT");
  EXPECT_EQ(UrlError("serial:/dev/ttyUSB0"), "--mavlink: \"serial:/dev/ttyUSB0\": expected serial:DEV:BAUD");
  EXPECT_EQ(UrlError("udp::14550"), "--mavlink: \"udp::14550\": no host (udp:HOST:PORT)");
  EXPECT_EQ(UrlError("udp:h:0"), "--mavlink: \"udp:h:0\": port \"0\" is not a number 1..65535");
  EXPECT_EQ(UrlError("udp:h:65536"), "--mavlink: \"udp:h:65536\": port \"65536\" is not a number 1..65535");
  EXPECT_EQ(UrlError("udpout:h:-5"), "--mavlink: \"udpout:h:-5\": port \"-5\" is not a number 1..65535");
  EXPECT_EQ(UrlError("udpout:h:"), "--mavlink: \"udpout:h:\": port \"\" is not a number 1..65535");
  EXPECT_EQ(UrlError("udpout:::1:14550"), "--mavlink: \"udpout:::1:14550\": host \"::1\" has a ':' (IPv6 is not supported)");
  EXPECT_EQ(UrlError("serial::115200"), "--mavlink: \"serial::115200\": no serial device (serial:DEV:BAUD)");
  EXPECT_EQ(UrlError("serial:/dev/ttyS0:fast"),
            "--mavlink: \"serial:/dev/ttyS0:fast\": baud rate \"fast\" is not a whole number > 0");
  EXPECT_EQ(UrlError("serial:/dev/ttyS0:0"), "--mavlink: \"serial:/dev/ttyS0:0\": baud rate \"0\" is not a whole number > 0");
}

// R_world_from_body of docs/geometry.md.
Eigen::Matrix3d Rotation(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

locate::WindowFix Located(const geometry::Pose<double>& pose) {
  locate::WindowFix window{7, 0.07, {}, {}};
  window.fix.ok = true;
  window.verdict = locate::Verdict::kOk;
  window.fix.pose = pose;
  window.fix.covariance = Eigen::Matrix<double, 6, 6>::Identity();
  return window;
}

// The message's attitude is T·R_site·F: site (x, y, z up) -> (north = y,
// east = x, down = -z), body FLU -> FRD; q and the Euler angles agree.
TEST(PoseMessage, AttitudeIsTheRotationOfTheAxes) {
  Eigen::Matrix3d t;
  t << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d f = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const std::string line = "csv\n";
  for (const geometry::Pose<double>& site :
       {geometry::Pose<double>{100, -200, 1500, 0.3, 0.05, -0.08}, geometry::Pose<double>{-1, 2, 3, -2.9, -0.2, 0.3},
        geometry::Pose<double>{0, 0, 0, 0, 0, 0}, geometry::Pose<double>{5, 6, 7, 3.1, 0.01, 0.4}}) {
    PoseMessage m;
    ASSERT_TRUE(MakePoseMessage({Located(site), live::CaptureStamp{}, line}, 0, &m));
    EXPECT_FLOAT_EQ(m.x, static_cast<float>(site.y_mm * 1e-3));
    EXPECT_FLOAT_EQ(m.y, static_cast<float>(site.x_mm * 1e-3));
    EXPECT_FLOAT_EQ(m.z, static_cast<float>(-site.z_mm * 1e-3));
    EXPECT_GE(m.yaw, -kPi);
    EXPECT_LE(m.yaw, kPi);
    const Eigen::Matrix3d want = t * Rotation(site.yaw_rad, site.pitch_rad, site.roll_rad) * f;
    EXPECT_LT((Rotation(m.yaw, m.pitch, m.roll) - want).norm(), 1e-6);
    EXPECT_GE(m.q[0], 0.0f);
    const Eigen::Quaterniond q(m.q[0], m.q[1], m.q[2], m.q[3]);
    EXPECT_NEAR(q.norm(), 1.0, 1e-6);
    EXPECT_LT((q.toRotationMatrix() - want).norm(), 1e-6);
  }
  // A level receiver with yaw 0 (body x along site x = east) heads east in NED: yaw +90 deg.
  PoseMessage m;
  ASSERT_TRUE(MakePoseMessage({Located({0, 0, 0, 0, 0, 0}), live::CaptureStamp{}, line}, 0, &m));
  EXPECT_FLOAT_EQ(m.yaw, static_cast<float>(kPi / 2));
  EXPECT_NEAR(m.q[0], std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(m.q[3], std::sqrt(0.5), 1e-7);
  const std::array<float, 4> q = QuaternionFromEuler(0, 0, kPi / 2);
  EXPECT_EQ(q, m.q);
}

TEST(PoseCovariance, ReorderedToMavlinkStatesInMetres) {
  // Distinct entries: c(i, j) = 10 i + j + 1 (+ symmetric), our order x, y, z, yaw, roll, pitch.
  Eigen::Matrix<double, 6, 6> c;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) c(i, j) = 10.0 * std::min(i, j) + std::max(i, j) + 1;
  const std::array<float, 21> m = MavlinkPoseCovariance(c);
  // MAVLink state k is ours from[k]; positions in m (mm * 1e-3).
  const int from[6] = {0, 1, 2, 4, 5, 3};
  const double scale[6] = {1e-3, 1e-3, 1e-3, 1, 1, 1};
  size_t n = 0;
  for (size_t r = 0; r < 6; ++r) {
    for (size_t k = r; k < 6; ++k, ++n) {
      EXPECT_EQ(UpperTriangleIndex(r, k), n);
      EXPECT_FLOAT_EQ(m[n], static_cast<float>(c(from[r], from[k]) * scale[r] * scale[k])) << r << "," << k;
    }
  }
  EXPECT_EQ(n, 21u);
  // The diagonal ArduPilot reads (0, 6, 11 position, 15, 18, 20 attitude).
  EXPECT_FLOAT_EQ(m[0], 1e-6f * 1);      // x x
  EXPECT_FLOAT_EQ(m[6], 1e-6f * 12);     // y y
  EXPECT_FLOAT_EQ(m[11], 1e-6f * 23);    // z z
  EXPECT_FLOAT_EQ(m[15], 45.0f);         // roll roll (ours 4)
  EXPECT_FLOAT_EQ(m[18], 56.0f);         // pitch pitch (ours 5)
  EXPECT_FLOAT_EQ(m[20], 34.0f);         // yaw yaw (ours 3)
}

TEST(PoseCovariance, UnknownIsNan) {
  EXPECT_TRUE(std::isnan(MavlinkPoseCovariance(Eigen::Matrix<double, 6, 6>::Zero())[0]));
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Identity();
  c(2, 3) = NAN;
  for (float v : MavlinkPoseCovariance(c)) EXPECT_TRUE(std::isnan(v));
  // Held-fixed parameters (zero rows) of a real fix are zero, not unknown.
  c = Eigen::Matrix<double, 6, 6>::Zero();
  c(0, 0) = c(1, 1) = 4.0;  // 2 mm
  const std::array<float, 21> m = MavlinkPoseCovariance(c);
  EXPECT_FLOAT_EQ(m[0], 4e-6f);
  EXPECT_EQ(m[11], 0.0f);
}

TEST(PoseMessage, LocatedWindowOnly) {
  locate::WindowFix window = Located({1234.5, -678.25, 950.0, 0.25, 0.0, 0.0});
  window.fix.covariance = Eigen::Matrix<double, 6, 6>::Zero();
  window.fix.covariance(0, 0) = 1.0;
  window.fix.covariance(1, 1) = 4.0;
  window.fix.covariance(3, 3) = 1e-4;
  window.fix.covariance(0, 3) = window.fix.covariance(3, 0) = 5e-3;  // x-yaw (mm rad)
  window.fix.quality = 87;
  live::CaptureStamp stamp;
  stamp.kind = live::CaptureStamp::Kind::kArrival;
  stamp.start_ns = 1700000000000000000 + 1999;
  stamp.end_ns = stamp.start_ns + 10000000;
  const std::string line = "csv\n";
  PoseMessage m;
  ASSERT_TRUE(MakePoseMessage({window, stamp, line}, 42, &m));
  EXPECT_EQ(m.time_usec, (stamp.start_ns + 5000000) / 1000);  // 1700000000005001 us
  EXPECT_EQ(m.time_usec, 1700000000005001u);
  EXPECT_TRUE(m.capture_time);
  EXPECT_FLOAT_EQ(m.x, -0.67825f);
  EXPECT_FLOAT_EQ(m.y, 1.2345f);
  EXPECT_FLOAT_EQ(m.z, -0.95f);
  EXPECT_FLOAT_EQ(m.yaw, static_cast<float>(kPi / 2 - 0.25));
  EXPECT_FLOAT_EQ(m.covariance[0], 4e-6f);  // north = site y
  EXPECT_FLOAT_EQ(m.covariance[6], 1e-6f);
  EXPECT_FLOAT_EQ(m.covariance[20], 1e-4f);
  // site x = MAVLink y, site yaw = pi/2 - MAVLink yaw: (y, yaw) = -(x, yaw) in m rad.
  EXPECT_FLOAT_EQ(m.covariance[UpperTriangleIndex(1, 5)], -5e-6f);
  EXPECT_EQ(m.covariance[UpperTriangleIndex(0, 5)], 0.0f);
  EXPECT_EQ(m.quality, 87);
  // A pose already in NED/FRD (vlp live --frames with axes = "ned") is sent as it is.
  ASSERT_TRUE(MakePoseMessage({window, stamp, line}, 42, &m, frames::Axes::kNed));
  EXPECT_FLOAT_EQ(m.x, 1.2345f);
  EXPECT_FLOAT_EQ(m.y, -0.67825f);
  EXPECT_FLOAT_EQ(m.z, 0.95f);
  EXPECT_FLOAT_EQ(m.yaw, 0.25f);
  EXPECT_FLOAT_EQ(m.covariance[0], 1e-6f);
  EXPECT_FLOAT_EQ(m.covariance[UpperTriangleIndex(0, 5)], 5e-6f);
  // No capture stamp: the send time.
  ASSERT_TRUE(MakePoseMessage({window, live::CaptureStamp{}, line}, 5000000999, &m));
  EXPECT_FALSE(m.capture_time);
  EXPECT_EQ(m.time_usec, 5000000u);
  // No position: nothing.
  window.fix.ok = false;
  window.verdict = locate::Verdict::kNoFix;
  window.fix.error = "no valid emitter in this window";
  EXPECT_FALSE(MakePoseMessage({window, stamp, line}, 42, &m));
}

}  // namespace
}  // namespace vlp::mavlink
