// One rule for every number the toolkit prints: no negative zero. printf
// writes -0.0 as "-0.000" and a tiny negative as "-0.000" too; a reader (or a
// diff against another tool) should see "0.000".
#pragma once

#include <string>

namespace vlp {

// -0.0 -> +0.0 (for printing with %g / %.17g, where only an exact zero prints as zero).
inline double NoNegativeZero(double v) { return v == 0 ? 0.0 : v; }

// Removes the '-' of every number in `text` whose digits are all zero
// ("-0", "-0.000", "-0.00e+00"), a number starting the text or following
// one of " ,;:[({=\t". Other text is left as it is.
void StripNegativeZeros(std::string& text);
std::string WithoutNegativeZeros(std::string text);

// A number in a message ("sample rate 1000000.5 Hz"): 12 significant
// digits, the shortest form that shows.
std::string NumberForMessage(double v);

// A double as a TOML float that reads back to the same double: 17
// significant digits, ".0" added to an integral value (so it stays a float).
std::string TomlFloat(double v);

// snprintf into a string, then StripNegativeZeros: printf for numeric output.
std::string FormatNumbers(const char* format, ...) __attribute__((format(printf, 1, 2)));
// The same, to stdout.
void PrintNumbers(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace vlp
