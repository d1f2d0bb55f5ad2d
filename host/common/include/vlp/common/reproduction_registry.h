// Reproductions of the papers' tables (`vlp reproduce <name> ...`) register
// here; host/reproduce builds the `reproduce` subcommand from the entries.
// Each entry adds its own nested subcommand (options and callback).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace vlp {

struct ReproductionEntry {
  std::string name;                              // e.g. "seed000-table2"
  std::function<void(CLI::App& reproduce)> add;  // adds reproduce.add_subcommand(name, ...)
};

inline std::vector<ReproductionEntry>& ReproductionRegistry() {
  static std::vector<ReproductionEntry> entries;
  return entries;
}

struct ReproductionRegistrar {
  ReproductionRegistrar(std::string name, std::function<void(CLI::App&)> add) {
    ReproductionRegistry().push_back({std::move(name), std::move(add)});
  }
};

}  // namespace vlp
