// A window report's impact rows (vlp/rows), one per emitter, each with the
// frequency its stream config gives the emitter.
#pragma once

#include <string>
#include <vector>

#include "vlp/protocol/messages.h"
#include "vlp/rows/impact_row.h"

namespace vlp::decode {

// Throws vlp::Error(source, ...) if the report names an emitter the config
// does not list.
std::vector<rows::ImpactRow> WindowRows(const protocol::StreamConfig& config, const protocol::WindowReport& report,
                                        const std::string& source);

}  // namespace vlp::decode
