// A further output of `vlp live` besides the fixes CSV (MAVLink, the live
// map): LivePipeline hands each sink every window it writes, in order, right
// after the window's CSV line. Sinks run on the pipeline's thread and must
// not block it: one that talks to a socket queues or drops, and counts.
#pragma once

#include <string>
#include <vector>

#include "vlp/live/capture_stamp.h"
#include "vlp/locate/locate_file.h"
#include "vlp/rows/impact_row.h"

namespace vlp::live {

struct LiveStats;  // live_pipeline.h

struct LiveFix {
  const locate::WindowFix& fix;  // as located: fix.fix.ok false for a window without a position
  const CaptureStamp& stamp;     // the window's capture interval in host time
  const std::string& csv_line;   // the line written to the fixes CSV (with its newline)
  // Given by LivePipeline (null from a caller that has none): the window's
  // impact rows as received (flags != 0: not used), and the run's counts up
  // to and including this window.
  const std::vector<rows::ImpactRow>* rows = nullptr;
  const LiveStats* stats = nullptr;
};

class FixSink {
 public:
  virtual ~FixSink() = default;
  virtual void TakeFix(const LiveFix& fix) = 0;
  // After the last window (end of input, a limit, Ctrl-C or a failed source).
  virtual void Finish() {}
};

}  // namespace vlp::live
