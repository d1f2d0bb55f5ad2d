// libFuzzer input as a file, for the parsers that read a path (the toolkit's
// TOML and CSV files): one file per process, rewritten for every input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace vlp::fuzz {

inline std::string InputFile(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string stem = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/vlp_fuzz_" + std::to_string(::getpid()) + "_";
  }();
  const std::string path = stem + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();  // the fuzzer's own environment, not an input
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace vlp::fuzz
