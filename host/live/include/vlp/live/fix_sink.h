// A further output of `vlp live` besides the fixes CSV (MAVLink, the live
// map): LivePipeline hands each sink every window it writes, in order, right
// after the window's CSV line. Sinks run on the pipeline's thread and must
// not block it: one that talks to a socket queues or drops, and counts.
#pragma once

#include <string>

#include "vlp/live/capture_stamp.h"
#include "vlp/locate/locate_file.h"

namespace vlp::live {

struct LiveFix {
  const locate::WindowFix& fix;  // as located: fix.fix.ok false for a window without a position
  const CaptureStamp& stamp;     // the window's capture interval in host time
  const std::string& csv_line;   // the line written to the fixes CSV (with its newline)
};

class FixSink {
 public:
  virtual ~FixSink() = default;
  virtual void TakeFix(const LiveFix& fix) = 0;
  // After the last window (end of input, a limit, Ctrl-C or a failed source).
  virtual void Finish() {}
};

}  // namespace vlp::live
