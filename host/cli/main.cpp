// `vlp`: the host toolkit's one command. Subcommands come from the modules
// (see vlp/common/command_registry.h); errors are one line on stderr and a
// non-zero exit status.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"vlp: visible-light positioning receiver toolkit (PSD + FDMA/CDMA)"};
  app.require_subcommand(1);
  auto entries = vlp::CommandRegistry();
  std::sort(entries.begin(), entries.end(),
            [](const vlp::CommandEntry& a, const vlp::CommandEntry& b) { return a.name < b.name; });
  for (const auto& entry : entries) entry.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const vlp::Error& e) {
    std::fprintf(stderr, "vlp: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vlp: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
