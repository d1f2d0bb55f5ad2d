// `vlp reproduce <name> ...`: the reproductions register themselves under
// "reproduce" (vlp/common/command_registry.h); this file only adds the parent.
#include "vlp/common/command_registry.h"

namespace {

const vlp::CommandRegistrar kRegistrar("reproduce", [](CLI::App& app) {
  auto* reproduce = app.add_subcommand("reproduce", "Reproduce a paper's table from our own code");
  reproduce->require_subcommand(1);
});

}  // namespace
