// `vlp reproduce <table> ...`: the reproductions register themselves
// (vlp/common/reproduction_registry.h); this file only gathers them.
#include <algorithm>

#include "vlp/common/command_registry.h"
#include "vlp/common/reproduction_registry.h"

namespace {

const vlp::CommandRegistrar kRegistrar("reproduce", [](CLI::App& app) {
  auto* reproduce = app.add_subcommand("reproduce", "Reproduce a paper's table from our own code");
  reproduce->require_subcommand(1);
  auto entries = vlp::ReproductionRegistry();
  std::sort(entries.begin(), entries.end(),
            [](const vlp::ReproductionEntry& a, const vlp::ReproductionEntry& b) { return a.name < b.name; });
  for (const auto& entry : entries) entry.add(*reproduce);
});

}  // namespace
