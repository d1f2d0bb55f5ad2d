// One line of a SocketCAN candump log: "(time) iface ID#DATA" (candump -l / -L;
// FD as "ID##<flags>DATA") or the default listing "iface ID [n] B0 B1 ...".
#pragma once

#include <cstdint>
#include <string>

#include "vlp/protocol/can_mapping.h"

namespace vlp::decode {

enum class CandumpLine { kFrame, kSkip, kMalformed };

// Parses line into frame. kSkip for blank lines, comments, remote frames and
// extended-id frames (8 hex digits: the protocol uses 11-bit ids only, and
// SocketCanSource skips them the same way); an id of other than 3 or 8
// digits is kMalformed.
// time_ns: the line's "(seconds.micros)" timestamp in ns, 0 if it has none.
CandumpLine ParseCandumpLine(const std::string& line, protocol::CanFrame& frame, int64_t* time_ns = nullptr);

}  // namespace vlp::decode
