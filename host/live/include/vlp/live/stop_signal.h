// SIGINT/SIGTERM -> a flag the live loops poll, so Ctrl-C ends a run with
// its summary instead of killing it. The handlers are restored on scope exit.
#pragma once

#include <atomic>
#include <csignal>

namespace vlp::live {

class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& flag() const;

 private:
  struct sigaction old_int_{}, old_term_{};
};

}  // namespace vlp::live
