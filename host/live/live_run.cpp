#include "vlp/live/live_run.h"

#include <algorithm>
#include <chrono>

namespace vlp::live {
namespace {

// Longest wait for input, so a stop request or the deadline is seen soon.
constexpr std::chrono::milliseconds kPollInterval{100};

}  // namespace

const char* StopReasonText(StopReason reason) {
  switch (reason) {
    case StopReason::kEndOfInput: return "end of input";
    case StopReason::kMaxWindows: return "--max-windows reached";
    case StopReason::kDuration: return "--duration elapsed";
    case StopReason::kInterrupted: return "interrupted";
  }
  return "stopped";
}

StopReason RunLive(FrameSource& source, LivePipeline& pipeline, const RunLimits& limits) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto duration = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.duration_s));
  SourceData data;
  for (;;) {
    if (limits.stop != nullptr && limits.stop->load()) return StopReason::kInterrupted;
    if (pipeline.done()) return StopReason::kMaxWindows;
    auto wait = kPollInterval;
    if (limits.duration_s > 0) {
      const auto left = start + duration - Clock::now();
      if (left <= Clock::duration::zero()) return StopReason::kDuration;
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::milliseconds>(left) + std::chrono::milliseconds(1));
    }
    switch (source.Next(wait, data)) {
      case SourceEvent::kCanFrame:
        pipeline.TakeCanFrame(data.frame, data.where);
        break;
      case SourceEvent::kBytes:
        pipeline.TakeBytes(data.bytes, data.size);
        break;
      case SourceEvent::kMalformed:
        pipeline.TakeMalformed(data.where);
        break;
      case SourceEvent::kTimeout:
        break;
      case SourceEvent::kEnd:
        pipeline.Finish();
        return StopReason::kEndOfInput;
    }
  }
}

}  // namespace vlp::live
