#pragma once
// Runs a shell command line for end-to-end tests of the `vlp` executable.

#include <string>

namespace vlp::test_support {

// std::system(command_line) with stdout and stderr captured into *out and
// *err (either may be null); returns the exit status, or -1 if the command
// did not exit normally.
int RunCommand(const std::string& command_line, std::string* out = nullptr, std::string* err = nullptr);

}  // namespace vlp::test_support
