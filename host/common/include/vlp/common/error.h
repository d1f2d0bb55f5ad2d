// Host-side error reporting. Every user-facing failure is one line that names
// the file (or option) and the problem; the `vlp` command prints it and exits
// non-zero. Host code only: the freestanding core never throws.
#pragma once

#include <stdexcept>
#include <string>

namespace vlp {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  // "FILE: problem" — the form every parser uses.
  Error(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem) {}
};

}  // namespace vlp
