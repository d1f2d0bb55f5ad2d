// One line of a SocketCAN candump log: "(time) iface ID#DATA" (candump -l / -L;
// FD as "ID##<flags>DATA") or the default listing "iface ID [n] B0 B1 ...".
#pragma once

#include <string>

#include "vlp/protocol/can_mapping.h"

namespace vlp::decode {

enum class CandumpLine { kFrame, kSkip, kMalformed };

// Parses line into frame. kSkip for blank lines, comments and remote/error frames.
CandumpLine ParseCandumpLine(const std::string& line, protocol::CanFrame& frame);

}  // namespace vlp::decode
