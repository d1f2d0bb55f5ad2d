#include "vlp/mavlink/mavlink_options.h"

#include <fstream>
#include <iterator>

#include "vlp/common/cli_options.h"
#include "vlp/common/error.h"
#include "vlp/protocol/crc16.h"

namespace vlp::mavlink {

void AddMavlinkOptions(CLI::App* sub, MavlinkArgs* args) {
  CLI::Option* url = sub->add_option(
      "--mavlink", args->url,
      "send each located window to an autopilot (docs/mavlink.md): udp:HOST:PORT (listen there, reply to\n"
      "the sender), udpout:HOST:PORT (send there) or serial:DEV:BAUD; HEARTBEAT at 1 Hz, TIMESYNC answered");
  sub->add_option("--mavlink-message", args->message,
                  "odometry (ODOMETRY #331) or vision_position_estimate (#102)")
      ->check(CLI::IsMember({"odometry", "vision_position_estimate"}))
      ->capture_default_str()
      ->needs(url);
  sub->add_option("--mavlink-frame", args->frame,
                  "ODOMETRY frame_id: local_frd (heading arbitrary, as ArduPilot wants) or local_ned (the site's\n"
                  "y axis points north); the numbers are the same: x = site y, y = site x, z = -site z")
      ->check(CLI::IsMember({"local_frd", "local_ned"}))
      ->capture_default_str()
      ->needs(url);
  sub->add_option("--mavlink-sysid", args->system_id,
                  "MAVLink system id (the autopilot's, as companion computers use); component id 197\n"
                  "(MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY)")
      ->check(cli::Count(1))
      ->check(cli::InRange(1, 255))
      ->capture_default_str()
      ->needs(url);
}

SinkOptions ToSinkOptions(const MavlinkArgs& args) {
  SinkOptions options;
  if (args.url.empty()) return options;
  options.url = ParseLinkUrl(args.url, "--mavlink");
  options.message = args.message == "vision_position_estimate" ? PositionMessage::kVisionPositionEstimate
                                                               : PositionMessage::kOdometry;
  options.frame = args.frame == "local_ned" ? LocalFrame::kLocalNed : LocalFrame::kLocalFrd;
  options.system_id = static_cast<uint8_t>(args.system_id);
  return options;
}

uint8_t ResetCounterOf(const std::vector<std::string>& paths) {
  uint16_t crc = protocol::kCrc16Init;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw Error(path, "cannot read it (for the MAVLink reset_counter)");
    crc = protocol::Crc16Update(crc, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  return static_cast<uint8_t>(crc & 0xFF);
}

}  // namespace vlp::mavlink
