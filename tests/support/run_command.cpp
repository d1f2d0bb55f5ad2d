#include "run_command.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "temp_path.h"

namespace vlp::test_support {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int RunCommand(const std::string& command_line, std::string* out, std::string* err) {
  static int calls = 0;
  const std::string stem = TempPath("run_command_" + std::to_string(++calls));
  const int status = std::system((command_line + " > " + stem + ".out 2> " + stem + ".err").c_str());
  if (out != nullptr) *out = ReadAll(stem + ".out");
  if (err != nullptr) *err = ReadAll(stem + ".err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace vlp::test_support
