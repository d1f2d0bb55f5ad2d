#include "vlp/common/number_format.h"

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace vlp {

void StripNegativeZeros(std::string& text) {
  size_t out = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool at_number = text[i] == '-' && i + 1 < text.size() &&
                           (std::isdigit(static_cast<unsigned char>(text[i + 1])) ||
                            (text[i + 1] == '.' && i + 2 < text.size() &&
                             std::isdigit(static_cast<unsigned char>(text[i + 2])))) &&
                           (i == 0 || std::strchr(" ,;:[({=\t\n", text[out - 1]) != nullptr);
    if (at_number) {
      // The mantissa: digits and one '.', up to an exponent or the end of the number.
      size_t j = i + 1;
      bool all_zero = true;
      while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.')) {
        if (text[j] != '0' && text[j] != '.') all_zero = false;
        ++j;
      }
      if (all_zero) continue;  // drop the '-'
    }
    text[out++] = text[i];
  }
  text.resize(out);
}

std::string WithoutNegativeZeros(std::string text) {
  StripNegativeZeros(text);
  return text;
}

namespace {

std::string VFormatNumbers(const char* format, va_list args) {
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  std::string text(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, format, again);
  va_end(again);
  StripNegativeZeros(text);
  return text;
}

}  // namespace

std::string FormatNumbers(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::string text = VFormatNumbers(format, args);
  va_end(args);
  return text;
}

void PrintNumbers(const char* format, ...) {
  va_list args;
  va_start(args, format);
  const std::string text = VFormatNumbers(format, args);
  va_end(args);
  std::fputs(text.c_str(), stdout);
}

std::string TomlFloat(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", NoNegativeZero(v));
  std::string s(buffer);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep TOML floats floats
  return s;
}

std::string NumberForMessage(double v) {
  std::ostringstream s;
  s.precision(12);
  s << NoNegativeZero(v);
  return s.str();
}

}  // namespace vlp
