// `vlp live` loses no data (vlp/common/output_file.h, input_file.h), through
// the `vlp` executable: the same items as tests/host/common/cli_output_test.cpp
// for the other commands.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "live_test_data.h"
#include "support/run_command.h"
#include "support/vlp_command.h"

namespace vlp::live {
namespace {

namespace fs = std::filesystem;
using test_support::ReadFile;
using test_support::RunVlp;

// The run ends with one error line (warnings about the input may come before).
bool OneErrorLine(const std::string& err, const std::string& text) {
  if (err.empty() || err.back() != '\n') return false;
  const size_t begin = err.rfind('\n', err.size() - 2);
  const std::string last = err.substr(begin == std::string::npos ? 0 : begin + 1);
  return last.rfind("vlp: error: " + text, 0) == 0;
}

struct Inputs {
  std::string calib, uart, candump;
};

const Inputs& Files() {
  static const Inputs in = [] {
    Inputs in;
    const calib::Calibration site = test_support::Site(2);
    in.calib = test_support::TempPath("live_calib.toml");
    calib::WriteCalibration(in.calib, site);
    in.uart = test_support::WriteTemp("live.bin", test_support::UartStream(test_support::Config(2), test_support::Windows(site, 5)));
    in.candump =
        test_support::WriteTemp("live.log", test_support::CandumpLog(test_support::Config(2), test_support::Windows(site, 5), false));
    return in;
  }();
  return in;
}

std::string Live(const std::string& out) {
  return "live --uart-file " + Files().uart + " --calib " + Files().calib + (out.empty() ? "" : " --out " + out);
}

TEST(LiveCliOutput, DevFullOnStdoutAndOnOutIsAnError) {
  std::string err;
  EXPECT_EQ(test_support::RunCommand("{ " + std::string(VLP_EXE) + " " + Live("") + " > /dev/full; }", nullptr, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, "stdout: write failed: No space left on device")) << err;
  EXPECT_EQ(RunVlp(Live("/dev/full"), &err), 2);
  EXPECT_TRUE(OneErrorLine(err, "/dev/full: write failed: No space left on device")) << err;
}

TEST(LiveCliOutput, AFailedWriteToARegularFileKeepsTheOldFile) {
  const std::string out = test_support::WriteTemp("live_old.csv", "old content\n");
  std::string said;
  test_support::RunCommand("(trap '' XFSZ; ulimit -f 0; " + std::string(VLP_EXE) + " " + Live(out) +
                               " 2>&1; echo status=$?) | cat",
                           &said);
  EXPECT_NE(said.find("vlp: error: " + out + ": write failed: File too large\nstatus=2\n"), std::string::npos)
      << said;
  EXPECT_EQ(ReadFile(out), "old content\n");
}

TEST(LiveCliOutput, AnOutputThatIsAnInputIsRefused) {
  const std::string uart = test_support::WriteTemp("live_self.bin", ReadFile(Files().uart));
  const std::string link = test_support::TempPath("live_self_link");
  fs::create_symlink(uart, link);
  std::string err;
  for (const std::string& out : {uart, link}) {
    EXPECT_EQ(RunVlp("live --uart-file " + uart + " --calib " + Files().calib + " --out " + out, &err), 2);
    EXPECT_TRUE(OneErrorLine(err, out + ": is also an input of this run (" + uart + ")")) << err;
    EXPECT_EQ(ReadFile(uart), ReadFile(Files().uart));
  }
  const std::string log = test_support::WriteTemp("live_self.log", ReadFile(Files().candump));
  EXPECT_EQ(RunVlp("live --candump-file " + log + " --calib " + Files().calib + " --out " + log, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, log + ": is also an input of this run")) << err;
  const std::string calib = test_support::WriteTemp("live_self_calib.toml", ReadFile(Files().calib));
  EXPECT_EQ(RunVlp("live --uart-file " + Files().uart + " --calib " + calib + " --out " + calib, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, calib + ": is also an input of this run")) << err;
  EXPECT_EQ(ReadFile(calib), ReadFile(Files().calib));
}

TEST(LiveCliOutput, SymlinkFifoAndDevNullAreWrittenThrough) {
  std::string err;
  const std::string reference = test_support::TempPath("live_reference.csv");
  ASSERT_EQ(RunVlp(Live(reference), &err), 0) << err;
  const std::string target = test_support::WriteTemp("live_target.csv", "old\n");
  const std::string link = test_support::TempPath("live_link");
  fs::create_symlink(target, link);
  ASSERT_EQ(RunVlp(Live(link), &err), 0) << err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(ReadFile(target), ReadFile(reference));
  const std::string fifo = test_support::TempPath("live_fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string through = test_support::TempPath("live_through");
  ASSERT_EQ(test_support::RunCommand("{ cat " + fifo + " > " + through + " & " + std::string(VLP_EXE) + " " +
                                         Live(fifo) + "; status=$?; wait; exit $status; }",
                                     nullptr, &err),
            0)
      << err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(ReadFile(through), ReadFile(reference));
  ASSERT_EQ(RunVlp(Live("/dev/null"), &err), 0) << err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(LiveCliOutput, AnOutputDirectoryIsRefusedBeforeAnyWork) {
  const std::string dir = test_support::TempPath("live_out_dir");
  fs::create_directories(dir);
  std::string err;
  EXPECT_EQ(RunVlp("live --uart-file " + test_support::TempPath("none.bin") + " --calib " + Files().calib + " --out " + dir,
                &err),
            2);
  EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << err;
}

TEST(LiveCliOutput, ABadInputLeavesTheOldOutput) {
  const std::string garbage = test_support::WriteTemp("live_garbage.bin", std::string(500, '\x55'));
  const std::string out = test_support::WriteTemp("live_keep.csv", "old content\n");
  std::string err;
  EXPECT_EQ(RunVlp("live --uart-file " + garbage + " --calib " + Files().calib + " --out " + out, &err), 2);
  EXPECT_EQ(ReadFile(out), "old content\n");
  EXPECT_EQ(RunVlp("live --candump-file " + garbage + " --calib " + Files().calib + " --out " + out, &err), 2);
  EXPECT_EQ(ReadFile(out), "old content\n");
}

TEST(LiveCliInput, ACandumpLogWithABomIsAcceptedByLiveAndDecode) {
  std::string err, expected, out;
  ASSERT_EQ(RunVlp("live --candump-file " + Files().candump + " --calib " + Files().calib, &err, &expected), 0) << err;
  const std::string bom = test_support::WriteTemp("live_bom.log", "\xEF\xBB\xBF" + ReadFile(Files().candump));
  ASSERT_EQ(RunVlp("live --candump-file " + bom + " --calib " + Files().calib, &err, &out), 0) << err;
  EXPECT_EQ(out, expected);
  ASSERT_EQ(RunVlp("decode --candump " + Files().candump, &err, &expected), 0) << err;
  ASSERT_EQ(RunVlp("decode --candump " + bom, &err, &out), 0) << err;
  EXPECT_EQ(out, expected);
}

TEST(LiveCliInput, DirectoryMissingAndUnreadableInputsSaySo) {
  const std::string dir = test_support::TempPath("live_in_dir");
  fs::create_directories(dir);
  const std::string missing = test_support::TempPath("live_missing");
  const std::string locked = test_support::WriteTemp("live_locked", ReadFile(Files().uart));
  ASSERT_EQ(::chmod(locked.c_str(), 0), 0);
  // Root reads any file: drop the capabilities that let it (setpriv, util-linux).
  const std::string as_user = ::geteuid() == 0 ? "setpriv --inh-caps=-dac_override,-dac_read_search "
                                                 "--bounding-set=-dac_override,-dac_read_search "
                                               : "";
  for (const char* option : {"--uart-file", "--candump-file"}) {
    std::string err;
    EXPECT_EQ(RunVlp(std::string("live ") + option + " " + dir + " --calib " + Files().calib, &err), 2);
    EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << err;
    EXPECT_EQ(RunVlp(std::string("live ") + option + " " + missing + " --calib " + Files().calib, &err), 2);
    EXPECT_TRUE(OneErrorLine(err, missing + ": cannot open: No such file or directory")) << err;
    EXPECT_EQ(test_support::RunCommand(as_user + VLP_EXE + " live " + option + " " + locked + " --calib " +
                                           Files().calib,
                                       nullptr, &err),
              2);
    EXPECT_TRUE(OneErrorLine(err, locked + ": cannot open: Permission denied")) << err;
  }
  std::string err;
  EXPECT_EQ(RunVlp("live --uart-file " + Files().uart + " --calib " + dir, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << err;
}

}  // namespace
}  // namespace vlp::live
