// `vlp reproduce optical-boundaries` loses no data (vlp/common/output_file.h), through
// the `vlp` executable: its stdout and the files of its output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_command.h"
#include "support/temp_path.h"

namespace {

namespace fs = std::filesystem;
using vlp::test_support::TempPath;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A small run against a one-row reference (the paper's other numbers are NaN).
std::string Reproduce(const std::string& out_dir) {
  const std::string ref = TempPath("ref/");
  fs::create_directories(ref);
  std::ofstream(ref + "seed002_headline_numbers.csv") << "quantity,value\nreceiver_noise_variance,1.04e-12\n";
  return std::string(VLP_EXE) + " reproduce optical-boundaries --points 3000 --radius-step-mm 25 --reference-dir " + ref +
         " --out-dir " + out_dir;
}

// The run ends with one error line.
bool EndsWithError(const std::string& err, const std::string& text) {
  if (err.empty() || err.back() != '\n') return false;
  const size_t begin = err.rfind('\n', err.size() - 2);
  return err.substr(begin == std::string::npos ? 0 : begin + 1) == "vlp: error: " + text;
}

TEST(Seed002Cli, StdoutOnDevFullIsAnError) {
  std::string err;
  EXPECT_EQ(vlp::test_support::RunCommand("{ " + Reproduce(TempPath("full_stdout")) + " > /dev/full; }", nullptr, &err),
            2);
  EXPECT_TRUE(EndsWithError(err, "stdout: write failed: No space left on device\n")) << err;
}

TEST(Seed002Cli, AFailedFileWriteIsAnErrorAndSymlinksKeepTheirTargets) {
  const std::string dir = TempPath("out");
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir + "/summary.md");
  std::string err;
  EXPECT_EQ(vlp::test_support::RunCommand(Reproduce(dir), nullptr, &err), 2);
  EXPECT_TRUE(EndsWithError(err, dir + "/summary.md: write failed: No space left on device\n")) << err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/summary.md")));
  // The tables written before it are whole files.
  EXPECT_EQ(Read(dir + "/seed002_headline.csv").substr(0, 44), "quantity,paper,ours,ours_over_paper,status\nr");
  // A symlink to a regular file: the file is written, the link kept.
  fs::remove(dir + "/summary.md");
  const std::string target = TempPath("summary_target.md");
  std::ofstream(target) << "old\n";
  fs::create_symlink(target, dir + "/summary.md");
  ASSERT_EQ(vlp::test_support::RunCommand(Reproduce(dir), nullptr, &err), 0) << err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/summary.md")));
  EXPECT_EQ(Read(target).rfind("# seed002 reproduction: optical boundaries", 0), 0u) << Read(target);
}

}  // namespace
