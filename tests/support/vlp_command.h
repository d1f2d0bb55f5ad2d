#pragma once
// The `vlp` executable under test and the files it writes, for end-to-end
// tests (the test target defines VLP_EXE="$<TARGET_FILE:vlp>").

#include <fstream>
#include <sstream>
#include <string>

#include "support/run_command.h"

namespace vlp::test_support {

// The file's bytes ("" if it cannot be opened).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

#ifdef VLP_EXE
// `vlp ARGS` through the shell; stderr first, as most tests check only the
// error line. Returns the exit status.
inline int RunVlp(const std::string& args, std::string* err = nullptr, std::string* out = nullptr) {
  return RunCommand(std::string(VLP_EXE) + " " + args, out, err);
}
#endif

}  // namespace vlp::test_support
