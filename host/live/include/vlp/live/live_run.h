// Drives a LivePipeline from a FrameSource until the input ends, the
// pipeline has its windows (LiveOptions::max_windows), the time is up, or
// `stop` is set (SIGINT).
#pragma once

#include <atomic>
#include <cstddef>

#include "vlp/live/frame_source.h"
#include "vlp/live/live_pipeline.h"

namespace vlp::live {

struct RunLimits {
  double duration_s = 0.0;     // 0: no limit (wall clock)
  const std::atomic<bool>* stop = nullptr;
};

enum class StopReason { kEndOfInput, kMaxWindows, kDuration, kInterrupted };

const char* StopReasonText(StopReason reason);

StopReason RunLive(FrameSource& source, LivePipeline& pipeline, const RunLimits& limits);

}  // namespace vlp::live
