// Subcommands of the `vlp` executable register themselves here, so that the
// command's main() needs no list of modules. Each module builds its command as
// a CMake OBJECT library named vlp_<name>_command (objects are always linked,
// so the static registrar below always runs).
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace vlp {

struct CommandEntry {
  std::string name;
  // Adds the subcommand (options and callback) to the application.
  std::function<void(CLI::App&)> add;
};

inline std::vector<CommandEntry>& CommandRegistry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::function<void(CLI::App&)> add) {
    CommandRegistry().push_back({std::move(name), std::move(add)});
  }
};

}  // namespace vlp
