#include "vlp/live/epoch_listener.h"

#include <time.h>

#include <cstdint>

namespace vlp::live {
namespace {

int64_t Ns(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

// The clocks' offset from the tightest of three realtime-monotonic-realtime
// readings (a preemption between two readings would skew one).
int64_t RealtimeMinusMonotonic() {
  int64_t best = 0, best_spread = INT64_MAX;
  for (int i = 0; i < 3; ++i) {
    const int64_t a = Ns(CLOCK_REALTIME), m = Ns(CLOCK_MONOTONIC), b = Ns(CLOCK_REALTIME);
    if (b - a < best_spread) {
      best_spread = b - a;
      best = a + (b - a) / 2 - m;
    }
  }
  return best;
}

}  // namespace

void EpochListener::Drain() {
  while (const auto edge = input_->WaitRisingEdge(std::chrono::milliseconds(0))) {
    edges_.Add(edge->count() + RealtimeMinusMonotonic());
    ++seen_;
  }
}

}  // namespace vlp::live
