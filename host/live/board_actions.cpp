#include "vlp/live/board_actions.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace vlp::live {

void PulseReset(OutputLine& line, std::chrono::milliseconds pulse) {
  line.Set(true);
  std::this_thread::sleep_for(pulse);
  line.Set(false);
}

EpochCollection CollectEpochs(RisingEdgeInput& input, size_t count, std::chrono::milliseconds timeout,
                              const std::atomic<bool>* stop,
                              const std::function<void(size_t, std::chrono::nanoseconds)>& on_pulse) {
  // Waits in short slices so a stop request is seen soon.
  constexpr std::chrono::milliseconds kSlice{100};
  EpochCollection c;
  std::chrono::milliseconds waited{0};
  while (count == 0 || c.timestamps.size() < count) {
    if (stop != nullptr && stop->load()) {
      c.interrupted = true;
      break;
    }
    if (waited >= timeout) {
      c.timed_out = true;
      break;
    }
    const auto slice = std::min(kSlice, timeout - waited);
    const std::optional<std::chrono::nanoseconds> t = input.WaitRisingEdge(slice);
    if (!t) {
      waited += slice;
      continue;
    }
    waited = std::chrono::milliseconds{0};
    c.timestamps.push_back(*t);
    if (on_pulse) on_pulse(c.timestamps.size(), *t);
  }
  return c;
}

EpochPeriod MeasurePeriod(const std::vector<std::chrono::nanoseconds>& t) {
  EpochPeriod p;
  if (t.size() < 2) return p;
  std::vector<double> d;
  for (size_t i = 1; i < t.size(); ++i) d.push_back(std::chrono::duration<double>(t[i] - t[i - 1]).count());
  p.intervals = d.size();
  double sum = 0;
  for (double x : d) sum += x;
  p.mean_s = sum / d.size();
  p.min_s = *std::min_element(d.begin(), d.end());
  p.max_s = *std::max_element(d.begin(), d.end());
  double ss = 0;
  for (double x : d) ss += (x - p.mean_s) * (x - p.mean_s);
  p.std_s = d.size() > 1 ? std::sqrt(ss / (d.size() - 1)) : 0.0;
  return p;
}

}  // namespace vlp::live
