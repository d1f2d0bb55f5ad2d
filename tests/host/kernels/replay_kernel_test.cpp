// `vlp replay` end to end with each kernel set (VLP_KERNEL): the bundled
// golden capture gives byte-identical rows with the portable and the AVX2
// kernels, for iq and goertzel, and an unknown set is a one-line error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "vlp/common/error.h"
#include "vlp/kernels/kernel_selection.h"
#include "vlp/replay/replay.h"

namespace vlp::kernels {
namespace {

const std::string kData = VLP_REPLAY_DATA_DIR;

// The golden capture's receiver.toml with its method replaced.
std::string ConfigWithMethod(const std::string& method) {
  std::ifstream in(kData + "/golden_3emitters.toml");
  std::ostringstream out;
  std::string line;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (line.rfind("method", 0) == 0) {
      line = "method = \"" + method + "\"";
      replaced = true;
    }
    out << line << "\n";
  }
  EXPECT_TRUE(replaced);
  const std::string name = "kernels_replay_" + method + "_" + std::to_string(::getpid()) + ".toml";
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << out.str();
  return path;
}

std::string Replay(const std::string& config, const char* kernel_set) {
  ::setenv("VLP_KERNEL", kernel_set, 1);
  replay::ReplayOptions o;
  o.capture_path = kData + "/golden_3emitters.wav";
  o.config_path = config;
  std::ostringstream out, log;
  replay::RunReplay(o, out, log);
  ::unsetenv("VLP_KERNEL");
  return out.str();
}

TEST(ReplayKernels, SameRowsWithEveryKernelSet) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "CPU has no AVX2";
  for (const char* method : {"iq", "goertzel"}) {
    const std::string config = ConfigWithMethod(method);
    const std::string portable = Replay(config, "portable");
    const std::string avx2 = Replay(config, "avx2");
    std::filesystem::remove(config);
    EXPECT_GT(portable.size(), 1000u) << method;
    EXPECT_EQ(avx2, portable) << method;
  }
}

TEST(ReplayKernels, UnknownKernelSetIsAnError) {
  const std::string config = ConfigWithMethod("iq");
  try {
    Replay(config, "neon9");
    ::unsetenv("VLP_KERNEL");
    FAIL() << "no error";
  } catch (const Error& e) {
    ::unsetenv("VLP_KERNEL");
    EXPECT_NE(std::string(e.what()).find("VLP_KERNEL: unknown kernel set 'neon9'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(config);
}

}  // namespace
}  // namespace vlp::kernels
