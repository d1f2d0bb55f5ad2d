// `vlp live`'s MAVLink options (--mavlink URL, --mavlink-message,
// --mavlink-frame, --mavlink-sysid) and the sink they make.
#pragma once

#include <string>
#include <vector>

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

// The reset_counter of a run: the low byte of the CRC-16 of these files'
// bytes (calib.toml, and frames.toml if any), so that it changes when either
// changes (a 1 in 256 chance that it does not) and stays the same across
// restarts with the same files. Throws vlp::Error naming a file it cannot read.
uint8_t ResetCounterOf(const std::vector<std::string>& paths);

}  // namespace vlp::mavlink
