// Each live fix stamped with its window's capture interval in host time
// (CLOCK_REALTIME ns), docs/protocol.md "Capture time":
//  - with the epoch line (`vlp live --sync-chip C --sync-line N`): the
//    firmware raises it once per window right after queuing the window's
//    frames; the kernel timestamps each rising edge. A window's frame is
//    matched with the latest edge before the frame's arrival (at most a
//    window old, and where the window index says the window's edge should
//    be: CaptureStamper): that edge is the capture end, the edge before it
//    (one window earlier) the start.
//  - without it: the frame's arrival minus the documented pipeline latency
//    (kAssumedLinkLatencyNs) is the end, end - N/fs the start.
// The output says which ("epoch", "arrival"; "none" without an arrival time).
#pragma once

#include <cstdint>
#include <deque>
#include <string>

namespace vlp::live {

// Firmware processing after the last sample plus the link, assumed when no
// epoch edge is available: the budget of docs/protocol.md.
inline constexpr int64_t kAssumedLinkLatencyNs = 1000000;

// Epoch edge timestamps, CLOCK_REALTIME ns, in arrival order (the last 256).
class EpochEdges {
 public:
  void Add(int64_t realtime_ns);
  // The latest edge at or before t_ns that is at most max_age_ns old, and the
  // edge before it (0 if none). False if there is none.
  bool Before(int64_t t_ns, int64_t max_age_ns, int64_t* edge, int64_t* previous) const;

 private:
  std::deque<int64_t> edges_;
  static constexpr size_t kKeep = 256;
};

struct CaptureStamp {
  enum class Kind { kNone, kArrival, kEpoch } kind = Kind::kNone;
  int64_t start_ns = 0, end_ns = 0;
  int64_t latency_ns = 0;  // arrival - end
};

// arrival_ns: when the window's last frame arrived (0: unknown); window_ns: N/fs.
CaptureStamp StampWindow(const EpochEdges* edges, int64_t arrival_ns, int64_t window_ns);

// StampWindow over a run, with the window index: the edges are one per
// window, so window w's edge is expected (w - v) windows after the edge of
// the last window v it stamped. A candidate edge more than half a window
// from that is another window's (its frame came late, or edges were lost):
// the window is stamped by arrival instead of by the wrong edge. After 16
// windows without an epoch stamp the expectation is dropped (the host's and
// the ADC's clocks drift apart).
class CaptureStamper {
 public:
  CaptureStamp Stamp(const EpochEdges* edges, int64_t arrival_ns, int64_t window_ns, uint64_t window_index);

 private:
  bool have_last_ = false;
  uint64_t last_window_ = 0;
  int64_t last_edge_ns_ = 0;
};

// ",t_host_ns,t_host_end_ns,latency_ms,stamp" and one row's values (no newline).
inline constexpr const char* kCaptureStampColumns = ",t_host_ns,t_host_end_ns,latency_ms,stamp";
std::string FormatCaptureStamp(const CaptureStamp& stamp);

}  // namespace vlp::live
