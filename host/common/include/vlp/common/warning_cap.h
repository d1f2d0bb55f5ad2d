// Caps a stream of one-line warnings: the first `limit` lines reach the
// target (stderr), the rest are only counted, and Summary() says how many were
// left out. 1 MB of garbage given to `vlp decode` is a few lines, not 4,067.
#pragma once

#include <cstddef>
#include <ostream>
#include <streambuf>
#include <string>

namespace vlp {

class WarningCap : private std::streambuf, public std::ostream {
 public:
  static constexpr size_t kDefaultLimit = 20;
  WarningCap(std::ostream& target, std::string tool, size_t limit = kDefaultLimit);

  size_t shown() const { return shown_; }
  size_t suppressed() const { return suppressed_; }
  // "TOOL: ... and M more warnings (N in all)" on the target if any were left out.
  void Summary();

 private:
  int overflow(int c) override;
  int sync() override;

  std::ostream& target_;
  std::string tool_;
  size_t limit_;
  size_t shown_ = 0, suppressed_ = 0;
  bool line_start_ = true, pass_ = true;
};

}  // namespace vlp
