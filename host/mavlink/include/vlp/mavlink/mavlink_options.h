// `vlp live`'s MAVLink options (--mavlink URL, --mavlink-message,
// --mavlink-frame, --mavlink-sysid) and the sink they make.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "vlp/mavlink/mavlink_sink.h"

namespace vlp::mavlink {

struct MavlinkArgs {
  std::string url;  // empty: no MAVLink output
  std::string message = "odometry";
  std::string frame = "local_frd";
  int system_id = 1;
};

void AddMavlinkOptions(CLI::App* sub, MavlinkArgs* args);

// The options as the sink takes them (parsed before any work: a bad URL fails first). Throws vlp::Error("--mavlink", ...) for a bad URL.
SinkOptions ToSinkOptions(const MavlinkArgs& args);

}  // namespace vlp::mavlink
