// `vlp`: the host toolkit's one command. Subcommands come from the modules
// (see vlp/common/command_registry.h); errors are one line on stderr
// ("vlp: error: ...") and exit status 2, a usage error (an unknown option or
// subcommand, a missing or bad value) as well as a failed run; `--help` and
// `--version` exit 0.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/progress.h"
// Generated into the build tree by host/cli/CMakeLists.txt; the firmware
// tests' reduced builds of this file (tests/firmware) go without.
#if __has_include("vlp_version.h")
#include "vlp_version.h"
#else
#define VLP_VERSION "unknown"
#define VLP_GIT_REVISION "unknown"
#endif

namespace {

constexpr int kErrorStatus = 2;
constexpr const char* kQuietHelp = "no progress lines on stderr (drawn only when stderr is a terminal)";

// --quiet on the top level and on every subcommand (before or after its name).
void AddQuiet(CLI::App& app) {
  if (app.get_option_no_throw("--quiet") == nullptr)
    app.add_flag_callback("--quiet,-q", [] { vlp::SetQuiet(true); }, kQuietHelp);
  for (CLI::App* sub : app.get_subcommands({}))
    if (!sub->get_name().empty()) AddQuiet(*sub);  // unnamed ones are option groups
}

// A required option has no default to show ("=0 REQUIRED" would mislead).
void HideDefaultsOfRequired(CLI::App& app) {
  for (CLI::Option* option : app.get_options())
    if (option->get_required()) option->default_str("");
  for (CLI::App* sub : app.get_subcommands({})) HideDefaultsOfRequired(*sub);
}

// The deepest subcommand given on the command line.
const CLI::App* DeepestParsed(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (!sub->get_name().empty()) return DeepestParsed(*sub);
  return &app;
}

// "unknown subcommand 'X' of vlp reproduce (one of: a, b)" when the command
// needs a subcommand and the first word after it names none; else "".
std::string UnknownSubcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* deepest = DeepestParsed(app);
  if (deepest->get_require_subcommand_min() == 0 || !deepest->get_subcommands().empty()) return "";
  std::vector<std::string> path;
  for (const CLI::App* a = deepest; a != &app; a = a->get_parent()) path.insert(path.begin(), a->get_name());
  size_t matched = 0;
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;
    if (matched < path.size() && path[matched] == argv[i]) {
      ++matched;
      continue;
    }
    if (matched < path.size()) continue;
    std::string names;
    for (const CLI::App* sub : deepest->get_subcommands({}))  // not the old names (group "")
      if (!sub->get_name().empty() && !sub->get_group().empty()) names += (names.empty() ? "" : ", ") + sub->get_name();
    std::string where = "vlp";
    for (const auto& p : path) where += " " + p;
    return std::string("unknown subcommand '") + argv[i] + "' of " + where + " (one of: " + names + ")";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vlp: visible-light positioning receiver toolkit (PSD + FDMA/CDMA)"};
  app.require_subcommand(1);
  // Every option's default shows in --help.
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", std::string("vlp ") + VLP_VERSION + " (git " + VLP_GIT_REVISION + ")",
                       "print the version and git revision, then exit");
  vlp::AddRegisteredCommands(app);
  AddQuiet(app);
  HideDefaultsOfRequired(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own exit codes (104-114) would tell a script nothing more than "usage error".
    std::string message = e.what();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr || dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
      const std::string unknown = UnknownSubcommand(app, argc, argv);
      if (!unknown.empty()) message = unknown;
    }
    std::fprintf(stderr, "vlp: error: %s\n", message.c_str());
    return kErrorStatus;
  } catch (const vlp::Error& e) {
    std::fprintf(stderr, "vlp: error: %s\n", e.what());
    return kErrorStatus;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vlp: error: %s\n", e.what());
    return kErrorStatus;
  }
  return 0;
}
