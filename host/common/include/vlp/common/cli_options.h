// Checks every numeric flag of the `vlp` subcommands shares, so that a bad
// value is one readable line ("--max-windows: must be a count >= 0, got -3")
// and exit status 2, whatever the command. CLI11's own CLI::Range lets NaN
// through and prints its bounds with full precision (a 300-digit DBL_MAX), and
// its unsigned conversion wraps "-3" around to 2^64 - 3; these do neither.
#pragma once

#include <CLI/CLI.hpp>

#include <limits>
#include <string>

namespace vlp::cli {

// A finite number (no nan, inf).
CLI::Validator Finite();
// A finite number > 0.
CLI::Validator Positive();
// A finite number >= 0.
CLI::Validator NonNegative();
// A finite number in [lo, hi] (or (lo, hi) with open ends); bounds printed with %g.
CLI::Validator InRange(double lo, double hi, bool open_lo = false, bool open_hi = false);
// A whole number >= min (also refuses "-3" for an unsigned target, which CLI11 would wrap).
CLI::Validator Count(long long min = 0);

// `name` with `old_name` as a hidden alias bound to the same value (a renamed
// flag keeps working for one release). With `required`, one of the two must be
// given; the error names the new spelling.
CLI::Option* AddRenamedOption(CLI::App* sub, const std::string& name, const std::string& old_name, std::string& value,
                              const std::string& description, bool required);
// An option group of `sub` left out of its help (for the old spellings):
// unlike an option's own group(""), its options keep their names in errors.
CLI::App* HiddenOptions(CLI::App* sub);

// A renamed subcommand's old name: a subcommand of `parent` left out of its
// help that, when used, notes the new name on stderr ("vlp: note: ...") and
// otherwise behaves as the new one once given the same options and callback.
CLI::App* AddOldSubcommandName(CLI::App& parent, const std::string& old_name, const std::string& new_name);

// Refuses both spellings together (and, with `required`, neither) once `sub` is parsed.
void CheckRenamed(CLI::App* sub, CLI::Option* primary, CLI::Option* alias, bool required);

template <typename T>
CLI::Option* AddRenamedOption(CLI::App* sub, const std::string& name, const std::string& old_name, T& value,
                              const std::string& description, const CLI::Validator& check) {
  CLI::Option* primary = sub->add_option(name, value, description)->check(check)->capture_default_str();
  CLI::Option* alias = HiddenOptions(sub)->add_option(old_name, value, description)->check(check);
  CheckRenamed(sub, primary, alias, false);
  return primary;
}

}  // namespace vlp::cli
