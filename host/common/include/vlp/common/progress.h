// Progress of a long run on stderr ("\rsimulate: 42% (420/1000 windows)"),
// only when stderr is a terminal and the user did not ask for --quiet: a
// redirected stderr (a log file, a CI job, a test) never sees "\r" lines.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace vlp {

// --quiet (global or per command) turns every progress line off.
void SetQuiet(bool quiet);
bool Quiet();

class Progress {
 public:
  // `label` starts each line; `total` items of `unit` (0: unknown total).
  Progress(std::string label, size_t total, std::string unit);
  ~Progress();  // Finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` items so far; redraws at most 4 times a second.
  void Update(size_t done);
  // Draws the last state and ends the line (once; only if anything was drawn or the run is done).
  void Finish();
  bool enabled() const { return enabled_; }

 private:
  void Draw(size_t done);

  std::string label_, unit_;
  size_t total_;
  size_t done_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace vlp
