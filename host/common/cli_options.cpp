#include "vlp/common/cli_options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <vector>

namespace vlp::cli {
namespace {

std::string Readable(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// "" if `text` is a finite number (stored in *v), else the complaint.
std::string ParseFinite(const std::string& text, double* v) {
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "not a number: '" + text + "'";
  if (!std::isfinite(*v)) return "must be a finite number, got " + text;
  return "";
}

}  // namespace

CLI::Validator Finite() {
  return CLI::Validator(
      [](std::string& text) {
        double v;
        return ParseFinite(text, &v);
      },
      "finite", "finite");
}

CLI::Validator InRange(double lo, double hi, bool open_lo, bool open_hi) {
  std::string description;
  if (std::isinf(hi)) description = std::string(open_lo ? "> " : ">= ") + Readable(lo);
  else if (std::isinf(lo)) description = std::string(open_hi ? "< " : "<= ") + Readable(hi);
  else
    description = std::string("in ") + (open_lo ? "(" : "[") + Readable(lo) + ", " + Readable(hi) + (open_hi ? ")" : "]");
  return CLI::Validator(
      [=](std::string& text) {
        double v;
        std::string problem = ParseFinite(text, &v);
        if (!problem.empty()) return problem;
        const bool below = open_lo ? !(v > lo) : !(v >= lo);
        const bool above = open_hi ? !(v < hi) : !(v <= hi);
        if (below || above) return "must be " + description + ", got " + text;
        return std::string();
      },
      description, "range");
}

CLI::Validator Positive() { return InRange(0, INFINITY, true, false); }
CLI::Validator NonNegative() { return InRange(0, INFINITY); }

CLI::Validator Count(long long min) {
  const std::string description = "count >= " + std::to_string(min);
  return CLI::Validator(
      [=](std::string& text) {
        // Base 0 like CLI11's own conversion, so 0x100 stays accepted; the
        // type's own range (e.g. a uint32 CAN base) is CLI11's to check.
        errno = 0;
        char* end = nullptr;
        bool below;
        if (text.find('-') != std::string::npos) {
          below = std::strtoll(text.c_str(), &end, 0) < min;
        } else {
          const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
          below = min > 0 && v < static_cast<unsigned long long>(min);
        }
        if (text.empty() || end != text.c_str() + text.size()) return "not a whole number: '" + text + "'";
        if (errno == ERANGE || below) return "must be a " + description + ", got " + text;
        return std::string();
      },
      description, "count");
}

CLI::App* HiddenOptions(CLI::App* sub) {
  for (CLI::App* group : sub->get_subcommands({}))
    if (group->get_name().empty() && group->get_group().empty()) return group;
  return sub->add_option_group("");
}

CLI::Option* AddRenamedOption(CLI::App* sub, const std::string& name, const std::string& old_name, std::string& value,
                              const std::string& description, bool required) {
  CLI::Option* primary = sub->add_option(name, value, required ? description + " (required)" : description);
  if (required) primary->default_str("");  // as for required(): no default to show
  CLI::Option* alias = HiddenOptions(sub)->add_option(old_name, value, description);
  CheckRenamed(sub, primary, alias, required);
  return primary;
}

void CheckRenamed(CLI::App* sub, CLI::Option* primary, CLI::Option* alias, bool required) {
  // CLI11's required() and excludes() cannot say "one of two spellings" without
  // naming the old one in --help; checked once `sub` is parsed. An app has one
  // parse-complete callback, so every renamed option of `sub` shares it.
  static std::map<CLI::App*, std::vector<std::function<void()>>> checks;
  auto& list = checks[sub];
  list.push_back([primary, alias, required] {
    if (primary->count() > 0 && alias->count() > 0)
      throw CLI::ExcludesError(primary->get_name() + " and its old spelling " + alias->get_name() +
                                   " were both given",
                               CLI::ExitCodes::ExcludesError);
    if (required && primary->count() == 0 && alias->count() == 0) throw CLI::RequiredError(primary->get_name());
  });
  if (list.size() == 1)
    sub->parse_complete_callback([&list] {
      for (const auto& check : list) check();
    });
}

CLI::App* AddOldSubcommandName(CLI::App& parent, const std::string& old_name, const std::string& new_name) {
  CLI::App* old = parent.add_subcommand(old_name, "old name of " + new_name);
  old->group("");  // not in --help
  std::string path = parent.get_name();
  for (const CLI::App* p = parent.get_parent(); p != nullptr && p->get_parent() != nullptr; p = p->get_parent())
    path = p->get_name() + " " + path;
  old->preparse_callback([path, old_name, new_name](std::size_t) {
    std::fprintf(stderr, "vlp: note: 'vlp %s %s' is now 'vlp %s %s'; the old name goes in a later release\n", path.c_str(),
                 old_name.c_str(), path.c_str(), new_name.c_str());
  });
  return old;
}

}  // namespace vlp::cli
