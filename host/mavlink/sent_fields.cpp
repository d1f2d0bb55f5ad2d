#include "vlp/mavlink/sent_fields.h"

namespace vlp::mavlink {

const std::vector<SentField>& SentFields() {
  static const std::vector<SentField> fields = {
      {"ODOMETRY", "time_usec", "us", "middle of the window's capture interval (CLOCK_REALTIME)"},
      {"ODOMETRY", "frame_id", "", "MAV_FRAME_LOCAL_FRD (20) or MAV_FRAME_LOCAL_NED (1): --mavlink-frame"},
      {"ODOMETRY", "child_frame_id", "", "MAV_FRAME_BODY_FRD (12)"},
      {"ODOMETRY", "x", "m", "site y"},
      {"ODOMETRY", "y", "m", "site x"},
      {"ODOMETRY", "z", "m", "minus site z (down)"},
      {"ODOMETRY", "q", "", "w, x, y, z: body FRD to the local frame, w >= 0"},
      {"ODOMETRY", "vx", "m/s", "NaN (not measured)"},
      {"ODOMETRY", "vy", "m/s", "NaN"},
      {"ODOMETRY", "vz", "m/s", "NaN"},
      {"ODOMETRY", "rollspeed", "rad/s", "NaN"},
      {"ODOMETRY", "pitchspeed", "rad/s", "NaN"},
      {"ODOMETRY", "yawspeed", "rad/s", "NaN"},
      {"ODOMETRY", "pose_covariance", "m, rad", "upper triangle, x, y, z, roll, pitch, yaw; all NaN if unknown"},
      {"ODOMETRY", "velocity_covariance", "", "all NaN (unknown)"},
      {"ODOMETRY", "reset_counter", "", "low byte of the CRC-16 of calib.toml and frames.toml: changes with them"},
      {"ODOMETRY", "estimator_type", "", "MAV_ESTIMATOR_TYPE_VISION (2)"},
      {"ODOMETRY", "quality", "%", "the fix's quality, 0..100"},
      {"VISION_POSITION_ESTIMATE", "usec", "us", "as ODOMETRY time_usec"},
      {"VISION_POSITION_ESTIMATE", "x", "m", "as ODOMETRY"},
      {"VISION_POSITION_ESTIMATE", "y", "m", "as ODOMETRY"},
      {"VISION_POSITION_ESTIMATE", "z", "m", "as ODOMETRY"},
      {"VISION_POSITION_ESTIMATE", "roll", "rad", "roll of body FRD in the local frame (Z-Y-X)"},
      {"VISION_POSITION_ESTIMATE", "pitch", "rad", "pitch"},
      {"VISION_POSITION_ESTIMATE", "yaw", "rad", "yaw, -pi..pi"},
      {"VISION_POSITION_ESTIMATE", "covariance", "m, rad", "as ODOMETRY pose_covariance"},
      {"VISION_POSITION_ESTIMATE", "reset_counter", "", "as ODOMETRY's"},
      {"HEARTBEAT", "type", "", "MAV_TYPE_ONBOARD_CONTROLLER (18)"},
      {"HEARTBEAT", "autopilot", "", "MAV_AUTOPILOT_INVALID (8)"},
      {"HEARTBEAT", "base_mode", "", "0"},
      {"HEARTBEAT", "custom_mode", "", "0"},
      {"HEARTBEAT", "system_status", "", "MAV_STATE_ACTIVE (4)"},
      {"HEARTBEAT", "mavlink_version", "", "3 (set by the generated code)"},
      {"TIMESYNC", "tc1", "ns", "our CLOCK_REALTIME when the request arrived"},
      {"TIMESYNC", "ts1", "ns", "the request's ts1, echoed"},
  };
  return fields;
}

}  // namespace vlp::mavlink
