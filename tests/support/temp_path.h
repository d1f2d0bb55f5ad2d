#pragma once
// Scratch files for host tests.
//
// ctest runs every test case as its own process, several at once, and a CI
// machine may run the release and sanitizer builds side by side. A fixed name
// under ::testing::TempDir() is then shared by concurrent writers: one test
// reads a file another is rewriting. Each process gets its own directory.

#include <string>

namespace vlp::test_support {

// A directory private to this test process (created on first use, removed
// with its contents when the process exits), ending in '/'.
const std::string& ProcessTempDir();

// ProcessTempDir() + name.
std::string TempPath(const std::string& name);

// Writes `content` (bytes as given) to TempPath(name); returns the path.
std::string WriteTempFile(const std::string& name, const std::string& content);

}  // namespace vlp::test_support
