#include "vlp/common/warning_cap.h"

namespace vlp {

WarningCap::WarningCap(std::ostream& target, std::string tool, size_t limit)
    : std::ostream(static_cast<std::streambuf*>(this)), target_(target), tool_(std::move(tool)), limit_(limit) {}

int WarningCap::overflow(int c) {
  if (c == std::streambuf::traits_type::eof()) return std::streambuf::traits_type::not_eof(c);
  if (line_start_) {
    pass_ = shown_ < limit_;
    if (!pass_) ++suppressed_;
    line_start_ = false;
  }
  if (pass_) target_.put(static_cast<char>(c));
  if (c == '\n') {
    line_start_ = true;
    if (pass_) ++shown_;
  }
  return c;
}

int WarningCap::sync() {
  target_.flush();
  return 0;
}

void WarningCap::Summary() {
  if (suppressed_ == 0) return;
  target_ << tool_ << ": ... and " << suppressed_ << " more warnings (" << shown_ + suppressed_ << " in all)\n";
  target_.flush();
}

}  // namespace vlp
