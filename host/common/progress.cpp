#include "vlp/common/progress.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>

namespace vlp {
namespace {

std::atomic<bool> g_quiet{false};

}  // namespace

void SetQuiet(bool quiet) { g_quiet = quiet; }
bool Quiet() { return g_quiet; }

Progress::Progress(std::string label, size_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(!g_quiet && ::isatty(STDERR_FILENO) != 0),
      last_draw_(std::chrono::steady_clock::now()) {
  if (enabled_) Draw(0);
}

Progress::~Progress() { Finish(); }

void Progress::Update(size_t done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  Draw(done);
}

void Progress::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  Draw(done_);
  std::fputc('\n', stderr);
}

void Progress::Draw(size_t done) {
  if (total_ > 0) {
    std::fprintf(stderr, "\r%s: %3zu%% (%zu/%zu %s)", label_.c_str(), done * 100 / total_, done, total_,
                 unit_.c_str());
  } else {
    std::fprintf(stderr, "\r%s: %zu %s", label_.c_str(), done, unit_.c_str());
  }
  std::fflush(stderr);
}

}  // namespace vlp
