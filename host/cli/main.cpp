// `vlp`: the host toolkit's one command. Subcommands come from the modules
// (see vlp/common/command_registry.h); errors are one line on stderr
// ("vlp: error: ...") and exit status 2, a usage error (an unknown option or
// subcommand, a missing or bad value) as well as a failed run; `--help` and
// `--version` (alone) exit 0.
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

// The names from `app` down to `sub`: {"reproduce", "weak-calibration"}.
std::vector<std::string> CommandPath(const CLI::App& app, const CLI::App* sub) {
  std::vector<std::string> path;
  for (const CLI::App* a = sub; a != &app; a = a->get_parent()) path.insert(path.begin(), a->get_name());
  return path;
}

// "vlp reproduce weak-calibration"
std::string CommandName(const std::vector<std::string>& path) {
  std::string name = "vlp";
  for (const auto& p : path) name += " " + p;
  return name;
}

// "unknown subcommand 'X' of vlp reproduce (one of: a, b)" when the command
// needs a subcommand and the first word after it names none; else "".
std::string UnknownSubcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* deepest = DeepestParsed(app);
  if (deepest->get_require_subcommand_min() == 0 || !deepest->get_subcommands().empty()) return "";
  const std::vector<std::string> path = CommandPath(app, deepest);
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
    return std::string("unknown subcommand '") + argv[i] + "' of " + CommandName(path) + " (one of: " + names + ")";
  }
  return "";
}

// "unknown option '--x' of vlp reproduce" when the command that lacks a
// required subcommand or option was also given an option it does not know:
// that is the mistake to name, not what is missing (CLI11 checks the
// requirements first); else "".
std::string UnknownOption(const CLI::App& app) {
  const CLI::App* deepest = DeepestParsed(app);
  for (const std::string& arg : deepest->remaining())
    if (arg.size() >= 2 && arg[0] == '-') return "unknown option '" + arg + "' of " + CommandName(CommandPath(app, deepest));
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
  } catch (const CLI::CallForVersion& e) {
    // `vlp --version` alone: a word beside it is a mistake, not to be ignored.
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--version") == 0) continue;
      std::fprintf(stderr, "vlp: error: --version takes no other arguments, got '%s'\n", argv[i]);
      return kErrorStatus;
    }
    return app.exit(e);
  } catch (const CLI::Success& e) {  // --help, --help-all
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own exit codes (104-114) would tell a script nothing more than "usage error".
    std::string message = e.what();
    const bool required = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr || required) {
      // An unknown subcommand first: the options after it are unknown for its sake.
      std::string unknown = UnknownSubcommand(app, argc, argv);
      if (unknown.empty() && required) unknown = UnknownOption(app);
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
