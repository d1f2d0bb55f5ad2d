// Every field of every message `vlp live --mavlink` sends, with its unit and
// what we put in it: docs/mavlink.md's field table, which tests/host/mavlink
// holds against this list and this list against the generated message
// definitions (every field named, none missing).
#pragma once

#include <vector>

namespace vlp::mavlink {

struct SentField {
  const char* message;  // MAVLink name, e.g. "ODOMETRY"
  const char* field;    // as in the message definition
  const char* unit;     // "" when none
  const char* value;    // what is sent
};

const std::vector<SentField>& SentFields();

}  // namespace vlp::mavlink
