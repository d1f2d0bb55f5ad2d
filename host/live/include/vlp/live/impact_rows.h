// A decoded window as the impact rows `vlp locate` would read back from
// `vlp decode`'s CSV of the same frames, so live fixes equal
// `vlp decode | vlp locate` bit for bit.
#pragma once

#include <vector>

#include "vlp/decode/replay_csv.h"
#include "vlp/locate/impacts_file.h"

namespace vlp::live {

// rows: one window's rows (decode::WindowRows); window/t_s of a window
// without rows come from first_sample / sample_rate_hz.
locate::ImpactWindow ToImpactWindow(uint32_t window, double t_s, const std::vector<decode::ReplayRow>& rows);

}  // namespace vlp::live
