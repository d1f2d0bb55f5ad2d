// A fixed-size text line for diagnostics without printf (no heap, no locale).
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::firmware {

class TextLine {
 public:
  TextLine& Add(const char* s) {
    while (*s != '\0' && size_ + 1 < sizeof(text_)) text_[size_++] = *s++;
    text_[size_] = '\0';
    return *this;
  }
  TextLine& Add(uint64_t v) {
    char digits[21];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0 && size_ + 1 < sizeof(text_)) text_[size_++] = digits[--n];
    text_[size_] = '\0';
    return *this;
  }
  TextLine& Add(uint32_t v) { return Add(static_cast<uint64_t>(v)); }
  TextLine& Add(int v) { return v < 0 ? Add("-").Add(static_cast<uint64_t>(-static_cast<int64_t>(v))) : Add(static_cast<uint64_t>(v)); }
  const char* c_str() const { return text_; }

 private:
  char text_[256] = {};
  size_t size_ = 0;
};

}  // namespace vlp::firmware
