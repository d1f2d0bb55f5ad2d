#include "temp_path.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vlp::test_support {
namespace {

void RemoveProcessTempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(ProcessTempDir(), ignored);
}

std::string MakeProcessTempDir() {
  std::string pattern = ::testing::TempDir();
  if (pattern.empty() || pattern.back() != '/') pattern += '/';
  pattern += "vlp_test_XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error(pattern + ": cannot create a temp directory");
  return pattern + '/';
}

}  // namespace

const std::string& ProcessTempDir() {
  static const std::string dir = MakeProcessTempDir();
  // Registered after `dir` is constructed, so it runs before `dir` is destroyed.
  static const bool removed_at_exit = std::atexit(RemoveProcessTempDir) == 0;
  (void)removed_at_exit;
  return dir;
}

std::string TempPath(const std::string& name) { return ProcessTempDir() + name; }

std::string WriteTempFile(const std::string& name, const std::string& content) {
  const std::string path = TempPath(name);
  std::ofstream out(path, std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error(path + ": cannot write");
  return path;
}

}  // namespace vlp::test_support
