#include "vlp/live/capture_stamp.h"

#include <cinttypes>
#include <cstdio>

namespace vlp::live {

void EpochEdges::Add(int64_t realtime_ns) {
  edges_.push_back(realtime_ns);
  if (edges_.size() > kKeep) edges_.pop_front();
}

bool EpochEdges::Before(int64_t t_ns, int64_t max_age_ns, int64_t* edge, int64_t* previous) const {
  for (size_t i = edges_.size(); i-- > 0;) {
    if (edges_[i] > t_ns) continue;
    if (t_ns - edges_[i] > max_age_ns) return false;
    *edge = edges_[i];
    *previous = i > 0 ? edges_[i - 1] : 0;
    return true;
  }
  return false;
}

CaptureStamp StampWindow(const EpochEdges* edges, int64_t arrival_ns, int64_t window_ns) {
  CaptureStamp s;
  if (arrival_ns <= 0) return s;
  int64_t edge = 0, previous = 0;
  // The frame follows its edge within a window (the next edge belongs to the next window).
  if (edges != nullptr && edges->Before(arrival_ns, window_ns, &edge, &previous)) {
    s.kind = CaptureStamp::Kind::kEpoch;
    s.end_ns = edge;
    // Consecutive windows: the previous edge is this window's start (the host clock's length of it).
    const int64_t gap = edge - previous;
    s.start_ns = previous > 0 && gap > window_ns / 2 && gap < window_ns + window_ns / 2 ? previous : edge - window_ns;
  } else {
    s.kind = CaptureStamp::Kind::kArrival;
    s.end_ns = arrival_ns - kAssumedLinkLatencyNs;
    s.start_ns = s.end_ns - window_ns;
  }
  s.latency_ns = arrival_ns - s.end_ns;
  return s;
}

CaptureStamp CaptureStamper::Stamp(const EpochEdges* edges, int64_t arrival_ns, int64_t window_ns,
                                   uint64_t window_index) {
  CaptureStamp s = StampWindow(edges, arrival_ns, window_ns);
  if (s.kind != CaptureStamp::Kind::kEpoch) {
    if (have_last_ && window_index > last_window_ + 16) have_last_ = false;
    return s;
  }
  if (have_last_ && window_index > last_window_) {
    const int64_t expected = last_edge_ns_ + static_cast<int64_t>(window_index - last_window_) * window_ns;
    const int64_t off = s.end_ns > expected ? s.end_ns - expected : expected - s.end_ns;
    if (off > window_ns / 2) return StampWindow(nullptr, arrival_ns, window_ns);  // another window's edge
  }
  have_last_ = true;
  last_window_ = window_index;
  last_edge_ns_ = s.end_ns;
  return s;
}

std::string FormatCaptureStamp(const CaptureStamp& s) {
  if (s.kind == CaptureStamp::Kind::kNone) return ",,,,none";
  char text[96];
  std::snprintf(text, sizeof(text), ",%" PRId64 ",%" PRId64 ",%.3f,%s", s.start_ns, s.end_ns, s.latency_ns / 1e6,
                s.kind == CaptureStamp::Kind::kEpoch ? "epoch" : "arrival");
  return text;
}

}  // namespace vlp::live
