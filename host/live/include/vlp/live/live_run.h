// Drives a LivePipeline from a FrameSource until the input ends, the
// pipeline has its windows (LiveOptions::max_windows), the time is up,
// `stop` is set (SIGINT), or the source fails (interface down or removed):
// then the pipeline is finished, so its summary counts what arrived, its
// sinks are finished, and the failure is returned for the caller to report
// after the summary.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>

#include "vlp/live/frame_source.h"
#include "vlp/live/live_pipeline.h"

namespace vlp::live {

struct RunLimits {
  double duration_s = 0.0;     // 0: no limit (wall clock)
  const std::atomic<bool>* stop = nullptr;
};

enum class StopReason { kEndOfInput, kMaxWindows, kDuration, kInterrupted, kSourceFailed };

const char* StopReasonText(StopReason reason);

// failure: the source's error message (kSourceFailed); without it the error is rethrown.
StopReason RunLive(FrameSource& source, LivePipeline& pipeline, const RunLimits& limits,
                   std::string* failure = nullptr);

}  // namespace vlp::live
