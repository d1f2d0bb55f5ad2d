// Subcommands of the `vlp` executable register themselves here, so that no
// source file lists them: `vlp <name>` (parent "") and nested ones such as
// `vlp reproduce <name>` (parent "reproduce") alike. Each module builds its
// command as a CMake OBJECT library and names it with vlp_add_command()
// (cmake/vlp_add_command.cmake); objects are always linked, so the static
// registrar below always runs.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vlp {

struct CommandEntry {
  std::string parent;  // "" for `vlp <name>`; else the top-level subcommand it nests under
  std::string name;
  // Adds the subcommand (options and callback) to its parent.
  std::function<void(CLI::App& parent)> add;
};

inline std::vector<CommandEntry>& CommandRegistry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

struct CommandRegistrar {
  // `vlp <name>`.
  CommandRegistrar(std::string name, std::function<void(CLI::App&)> add)
      : CommandRegistrar("", std::move(name), std::move(add)) {}
  // `vlp <parent> <name>`.
  CommandRegistrar(std::string parent, std::string name, std::function<void(CLI::App&)> add) {
    CommandRegistry().push_back({std::move(parent), std::move(name), std::move(add)});
  }
};

// Adds every registered command to `app`, each level sorted by name (the
// order of static initialisation across objects is unspecified).
inline void AddRegisteredCommands(CLI::App& app) {
  auto entries = CommandRegistry();
  std::sort(entries.begin(), entries.end(), [](const CommandEntry& a, const CommandEntry& b) {
    return std::make_pair(!a.parent.empty(), a.name) < std::make_pair(!b.parent.empty(), b.name);
  });
  for (const auto& entry : entries) {
    if (entry.parent.empty()) {
      entry.add(app);
      continue;
    }
    const auto parents = app.get_subcommands([&](CLI::App* sub) { return sub->get_name() == entry.parent; });
    if (parents.empty())  // a link error in all but name: the parent's module is not in the build
      throw std::logic_error("vlp " + entry.parent + " " + entry.name + ": no command '" + entry.parent + "'");
    entry.add(*parents.front());
  }
}

}  // namespace vlp
