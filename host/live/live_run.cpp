#include "vlp/live/live_run.h"

#include <algorithm>
#include <chrono>

#include "vlp/common/error.h"

namespace vlp::live {
namespace {

// Longest wait for input, so a stop request or the deadline is seen soon.
constexpr std::chrono::milliseconds kPollInterval{100};

}  // namespace

const char* StopReasonText(StopReason reason) {
  switch (reason) {
    case StopReason::kEndOfInput: return "end of input";
    case StopReason::kMaxWindows: return "--max-windows reached";
    case StopReason::kDuration: return "--duration-s elapsed";
    case StopReason::kInterrupted: return "interrupted";
    case StopReason::kSourceFailed: return "the source failed";
  }
  return "stopped";
}

namespace {

StopReason Loop(FrameSource& source, LivePipeline& pipeline, const RunLimits& limits) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto duration = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.duration_s));
  SourceData data;
  // Host-side losses are checked when idle and at the end, not per frame.
  auto check_lost = [&](const std::string& where) { pipeline.TakeLostFrames(source.lost_frames(), where); };
  // A stop cuts the stream: what was received of an incomplete window is counted too.
  auto stop = [&](StopReason reason) {
    check_lost("at stop");
    pipeline.Finish("at stop");
    return reason;
  };
  for (;;) {
    if (limits.stop != nullptr && limits.stop->load()) return stop(StopReason::kInterrupted);
    if (pipeline.done()) return stop(StopReason::kMaxWindows);
    auto wait = kPollInterval;
    if (limits.duration_s > 0) {
      const auto left = start + duration - Clock::now();
      if (left <= Clock::duration::zero()) return stop(StopReason::kDuration);
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::milliseconds>(left) + std::chrono::milliseconds(1));
    }
    switch (source.Next(wait, data)) {
      case SourceEvent::kCanFrame:
        pipeline.TakeCanFrame(data.frame, data.where, data.arrival_ns);
        break;
      case SourceEvent::kBytes:
        pipeline.TakeBytes(data.bytes, data.size, data.arrival_ns);
        break;
      case SourceEvent::kMalformed:
        pipeline.TakeMalformed(data.where);
        break;
      case SourceEvent::kTimeout:
        check_lost("while idle");
        break;
      case SourceEvent::kEnd:
        check_lost("at end of input");
        pipeline.Finish();
        return StopReason::kEndOfInput;
    }
  }
}

}  // namespace

StopReason RunLive(FrameSource& source, LivePipeline& pipeline, const RunLimits& limits, std::string* failure) {
  StopReason reason;
  try {
    reason = Loop(source, pipeline, limits);
  } catch (const Error& e) {
    if (failure == nullptr) throw;
    *failure = e.what();
    pipeline.TakeLostFrames(source.lost_frames(), "when the source failed");
    pipeline.Finish();
    reason = StopReason::kSourceFailed;
  }
  pipeline.FinishSinks();
  return reason;
}

}  // namespace vlp::live
