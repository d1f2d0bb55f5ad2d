// No lost data, through the `vlp` executable, for every command that writes
// (vlp/common/output_file.h) and every reader of the toolkit's text files
// (vlp/common/input_file.h): outputs that are inputs, directories, special
// files and symlinks, failed writes (/dev/full, a full file-size limit), a bad
// input leaving the old output, BOMs, directory and unreadable inputs.
// The reproductions (`vlp reproduce ...`), which write folders: failed writes,
// and an output folder that holds their inputs (the reference tables).
// (`vlp live` has the same tests in tests/host/live/cli_output_test.cpp.)
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/vlp_command.h"
#include "support/temp_path.h"

namespace {

using vlp::test_support::ReadFile;
using vlp::test_support::RunVlp;
using vlp::test_support::TempPath;
using vlp::test_support::WriteTempFile;
namespace fs = std::filesystem;

// A small scenario: 4 emitters, 6 poses of 2 short windows (a few ms of capture).
const char* kScenario = R"(sample_rate_hz = 1000000
window_samples = 2000
seed = 1
method = "iq"
[psd]
length_x_mm = 9.0
length_y_mm = 9.0
bandwidth_hz = 200000
responsivity_a_per_w = 0.5
[lens]
focal_length_mm = 8.0
aperture_area_mm2 = 28.0
[adc]
bits = 12
full_scale_ua = 4.0
[noise]
snr_dbhz = 90
[[emitter]]
id = 1
position_mm = [-500.0, -500.0, 3000.0]
half_power_angle_deg = 60
power_w = 1.0
frequency_hz = 50000
[[emitter]]
id = 2
position_mm = [500.0, -500.0, 3000.0]
half_power_angle_deg = 60
power_w = 1.0
frequency_hz = 70000
[[emitter]]
id = 3
position_mm = [500.0, 500.0, 3000.0]
half_power_angle_deg = 60
power_w = 1.0
frequency_hz = 90000
[[emitter]]
id = 4
position_mm = [-500.0, 500.0, 3000.0]
half_power_angle_deg = 60
power_w = 1.0
frequency_hz = 110000
[[pose]]
position_mm = [-400.0, -200.0, 0.0]
windows = 2
[[pose]]
position_mm = [0.0, -200.0, 0.0]
windows = 2
[[pose]]
position_mm = [400.0, -200.0, 0.0]
windows = 2
[[pose]]
position_mm = [-400.0, 200.0, 0.0]
windows = 2
[[pose]]
position_mm = [0.0, 200.0, 0.0]
windows = 2
[[pose]]
position_mm = [400.0, 200.0, 0.0]
yaw_deg = 30
windows = 2
)";

// stdout to `target` (RunCommand's own redirection is outside the braces).
int VlpStdoutTo(const std::string& args, const std::string& target, std::string* err) {
  return vlp::test_support::RunCommand("{ " + std::string(VLP_EXE) + " " + args + " > " + target + "; }", nullptr, err);
}

// calib.toml's last digits differ from run to run (Ceres); its keys do not.
std::string Comparable(const std::string& text, bool exact) {
  if (exact) return text;
  std::istringstream in(text);
  std::string line, keys;
  while (std::getline(in, line)) keys += line.substr(0, line.find(" = ")) + "\n";
  return keys;
}

bool IsSymlink(const std::string& p) { return fs::is_symlink(fs::symlink_status(p)); }

// The files a whole run of the tool chain makes, once per test process.
struct Chain {
  std::string dir, scenario, site, capture, receiver, truth, impacts, calib, fixes, uart, candump;
};

const Chain& Files() {
  static const Chain c = [] {
    Chain c;
    c.dir = TempPath("chain/");
    c.scenario = WriteTempFile("scenario.toml", kScenario);
    c.site = std::string(VLP_SOURCE_DIR) + "/scenarios/default-site.toml";
    c.uart = std::string(VLP_SOURCE_DIR) + "/tests/fuzz_seeds/stream_decode_fuzzer/uart.seed";
    c.candump = std::string(VLP_SOURCE_DIR) + "/tests/fuzz_seeds/stream_decode_fuzzer/candump.seed";
    c.capture = c.dir + "capture.wav";
    c.receiver = c.dir + "receiver.toml";
    c.truth = c.dir + "truth.csv";
    c.impacts = c.dir + "impacts.csv";
    c.calib = c.dir + "calib.toml";
    c.fixes = c.dir + "fixes.csv";
    std::string err;
    if (RunVlp("simulate " + c.scenario + " --out-dir " + c.dir, &err) != 0 ||
        RunVlp("replay " + c.capture + " --config " + c.receiver + " --out " + c.impacts, &err) != 0 ||
        RunVlp("calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + c.site + " --out " + c.calib,
            &err) != 0 ||
        RunVlp("locate " + c.impacts + " --calib " + c.calib + " --out " + c.fixes, &err) != 0)
      throw std::runtime_error("the tool chain failed: " + err);
    return c;
  }();
  return c;
}

// Valid firmware config words for `vlp config --from-words`.
const char* kConfigWords = "fs=250000 window=5000 taper=0.25 estimator=magnitude emitter=3:6000 emitter=4:8000";

// Every writing command, its output given by "--out OUT" (or "> OUT" for the
// stdout-only ones).
struct Writer {
  const char* name;
  std::string args;  // with OUT where the output goes
  bool exact = true;  // the same bytes every run
};

std::vector<Writer> FileWriters() {
  const Chain& c = Files();
  return {
      {"replay", "replay " + c.capture + " --config " + c.receiver + " --out OUT"},
      {"decode", "decode --keep-going " + c.uart + " --out OUT"},
      {"decode --candump", "decode --keep-going --candump " + c.candump + " --out OUT"},
      {"calibrate", "calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + c.site + " --out OUT", false},
      {"calibrate --write-obs", "calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + c.site +
                                    " --out " + TempPath("unused_calib.toml") + " --write-obs OUT"},
      {"locate", "locate " + c.impacts + " --calib " + c.calib + " --out OUT"},
      {"config --from-words", "config --from-words " + std::string(kConfigWords) + " --out OUT"},
      {"config --to-words", "config --to-words " + c.receiver + " --out OUT"},
  };
}

std::vector<Writer> StdoutWriters() {
  const Chain& c = Files();
  return {
      {"simulate", "simulate " + c.scenario + " --out-dir " + TempPath("sim_stdout")},
      {"replay", "replay " + c.capture + " --config " + c.receiver},
      {"decode", "decode --keep-going " + c.uart},
      {"decode --candump", "decode --keep-going --candump " + c.candump},
      {"calibrate", "calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + c.site + " --out " +
                        TempPath("stdout_calib.toml")},
      {"locate", "locate " + c.impacts + " --calib " + c.calib},
      {"accuracy", "accuracy " + c.fixes + " --truth " + c.truth},
      {"boundaries", "boundaries --half-angle-deg 38 --power-w 0.055 --area-m2 1e-4 --height-m 1 "
                     "--q-factor 4.575,0.28128,0.175,10.23e-6"},
      {"config --from-words", "config --from-words " + std::string(kConfigWords)},
      {"config --to-words", "config --to-words " + c.receiver},
  };
}

// The reproductions, small: each writes into "--out-dir DIR".
struct Reproduction {
  const char* name;
  std::string args;        // with DIR for the output folder
  std::string output;      // one of the files it writes there
  bool reads_reference;    // compares with tables of --reference-dir
};

std::vector<Reproduction> Reproductions() {
  return {
      {"multiple-access-table2", "reproduce multiple-access-table2 --trials 1 --no-plots --out-dir DIR",
       "seed000_table2_fdma_iq_10bit.csv", true},
      {"multiple-access-table4", "reproduce multiple-access-table4 --trials 1 --out-dir DIR",
       "seed000-table4_summary.md", true},
      {"multiple-access-mai", "reproduce multiple-access-mai --trials 1 --no-plots --out-dir DIR", "seed000_mai_pic.csv",
       false},
      {"weak-calibration", "reproduce weak-calibration --runs 1 --starts 1 --ga-script '' --plot-script '' --out-dir DIR",
       "seed003_table4_rotation.csv", true},
      {"optical-boundaries", "reproduce optical-boundaries --points 2000 --radius-step-mm 50 --out-dir DIR",
       "seed002_headline.csv", true},
  };
}

std::string WithDir(std::string args, const std::string& dir) {
  const size_t at = args.find("DIR");
  return args.replace(at, 3, dir);
}

std::string With(std::string args, const std::string& out) {
  const size_t at = args.find("OUT");
  return args.replace(at, 3, out);
}

// The run ends with one error line (warnings about the input may come before).
bool OneErrorLine(const std::string& err, const std::string& text) {
  if (err.empty() || err.back() != '\n') return false;
  const size_t begin = err.rfind('\n', err.size() - 2);
  const std::string last = err.substr(begin == std::string::npos ? 0 : begin + 1);
  return last.rfind("vlp: error: " + text, 0) == 0;
}

TEST(CliOutput, StdoutOnDevFullIsAnErrorForEveryCommand) {
  for (const Writer& w : StdoutWriters()) {
    std::string err;
    EXPECT_EQ(VlpStdoutTo(w.args, "/dev/full", &err), 2) << w.name;
    EXPECT_TRUE(OneErrorLine(err, "stdout: write failed: No space left on device")) << w.name << ": " << err;
    EXPECT_EQ(VlpStdoutTo(w.args, "/dev/null", &err), 0) << w.name << ": " << err;
  }
}

TEST(CliOutput, OutOnDevFullIsAnErrorForEveryCommand) {
  for (const Writer& w : FileWriters()) {
    std::string err;
    EXPECT_EQ(RunVlp(With(w.args, "/dev/full"), &err), 2) << w.name;
    EXPECT_TRUE(OneErrorLine(err, "/dev/full: write failed: No space left on device")) << w.name << ": " << err;
  }
  // simulate writes into its --out-dir: a symlinked capture.wav writes /dev/full.
  const std::string dir = TempPath("sim_full/");
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir + "capture.wav");
  std::string err;
  EXPECT_EQ(RunVlp("simulate " + Files().scenario + " --out-dir " + dir, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, dir + "capture.wav: write failed: No space left on device")) << err;
  EXPECT_FALSE(fs::exists(dir + "truth.csv")) << "nothing committed after a failed write";
}

TEST(CliOutput, ReproductionsFailOnAFullStdoutOrFile) {
  for (const Reproduction& r : Reproductions()) {
    std::string err;
    EXPECT_EQ(VlpStdoutTo(WithDir(r.args, TempPath(std::string("full_stdout_") + r.name)), "/dev/full", &err), 2)
        << r.name;
    EXPECT_TRUE(OneErrorLine(err, "stdout: write failed: No space left on device")) << r.name << ": " << err;
    // One of its files a symlink to /dev/full.
    const std::string dir = TempPath(std::string("full_file_") + r.name);
    fs::create_directories(dir);
    fs::create_symlink("/dev/full", dir + "/" + r.output);
    EXPECT_EQ(RunVlp(WithDir(r.args, dir), &err), 2) << r.name;
    EXPECT_TRUE(OneErrorLine(err, dir + "/" + r.output + ": write failed: No space left on device"))
        << r.name << ": " << err;
  }
}

// A regular file that cannot grow (the file-size limit, EFBIG, the way a full
// disk's ENOSPC comes): an error, and the file as it was before.
TEST(CliOutput, FailedWriteToARegularFileKeepsTheOldFile) {
  for (const Writer& w : FileWriters()) {
    const std::string out = WriteTempFile("old_output", "old content\n");
    // No byte may be written to a regular file; SIGXFSZ ignored so that
    // write(2) fails with EFBIG instead of killing vlp. Its messages go
    // through a pipe (the limit is on regular files only).
    std::string said;
    vlp::test_support::RunCommand("(trap '' XFSZ; ulimit -f 0; " + std::string(VLP_EXE) + " " + With(w.args, out) +
                                      " 2>&1; echo status=$?) | cat",
                                  &said);
    EXPECT_NE(said.find("vlp: error: " + out + ": write failed: File too large\nstatus=2\n"), std::string::npos)
        << w.name << ": " << said;
    EXPECT_EQ(ReadFile(out), "old content\n") << w.name;
  }
}

TEST(CliOutput, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  const Chain& c = Files();
  const std::string uart = WriteTempFile("in.uart", ReadFile(c.uart));
  const std::string link = TempPath("link_to_input");
  fs::create_symlink(uart, link);
  const std::string hard = TempPath("hard_link_to_input");
  fs::create_hard_link(uart, hard);
  for (const std::string& out : {uart, link, hard}) {
    std::string err;
    EXPECT_EQ(RunVlp("decode " + uart + " --out " + out, &err), 2) << out;
    EXPECT_TRUE(OneErrorLine(err, out + ": is also an input of this run (" + uart + ")")) << err;
    EXPECT_EQ(ReadFile(uart), ReadFile(c.uart));
  }
  const std::string capture = WriteTempFile("in.wav", ReadFile(c.capture));
  std::string err;
  EXPECT_EQ(RunVlp("replay " + capture + " --config " + c.receiver + " --out " + capture, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, capture + ": is also an input of this run")) << err;
  EXPECT_EQ(ReadFile(capture), ReadFile(c.capture));
  const std::string impacts = WriteTempFile("in_impacts.csv", ReadFile(c.impacts));
  EXPECT_EQ(RunVlp("locate " + impacts + " --calib " + c.calib + " --out " + impacts, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, impacts + ": is also an input of this run")) << err;
  EXPECT_EQ(ReadFile(impacts), ReadFile(c.impacts));
  const std::string site = WriteTempFile("in_site.toml", ReadFile(c.site));
  EXPECT_EQ(RunVlp("calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + site + " --out " + site,
                &err),
            2);
  EXPECT_TRUE(OneErrorLine(err, site + ": is also an input of this run")) << err;
  EXPECT_EQ(ReadFile(site), ReadFile(c.site));
  const std::string scenario_dir = TempPath("sim_self/");
  fs::create_directories(scenario_dir);
  const std::string scenario = scenario_dir + "truth.csv";  // the scenario named like an output
  fs::copy_file(c.scenario, scenario);
  EXPECT_EQ(RunVlp("simulate " + scenario + " --out-dir " + scenario_dir, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, scenario + ": is also an input of this run")) << err;
  EXPECT_EQ(ReadFile(scenario), kScenario);
}

// Every file under `dir` (relative path -> bytes).
std::map<std::string, std::string> Snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path().string());
  return files;
}

// `vlp reproduce multiple-access-table2 --out-dir <the reference folder>` used
// to overwrite the paper's table and then compare it with itself. An output
// folder that holds an input is refused before any work, however it is named.
TEST(CliOutput, AReproductionIntoItsReferenceFolderIsRefusedBeforeAnyWork) {
  // A copy of the data `vlp` finds beside itself (<build>/share/vlp).
  const std::string data = TempPath("data");
  fs::copy(fs::path(VLP_EXE).parent_path().parent_path() / "share/vlp", data, fs::copy_options::recursive);
  const std::string reference = data + "/reference";
  const std::map<std::string, std::string> before = Snapshot(data);
  ASSERT_GT(before.size(), 10u);
  const std::string link = TempPath("reference_link");
  fs::create_symlink(reference, link);
  for (const Reproduction& r : Reproductions()) {
    if (!r.reads_reference) continue;
    struct Case {
      std::string out_dir, command;
    };
    const std::vector<Case> cases = {
        {reference, std::string(VLP_EXE) + " " + WithDir(r.args, reference) + " --reference-dir " + reference},
        // The default --reference-dir (the data beside vlp, here $VLP_DATA_DIR's).
        {reference, "VLP_DATA_DIR=" + data + " " + VLP_EXE + " " + WithDir(r.args, reference)},
        // The same folder by another name.
        {link, std::string(VLP_EXE) + " " + WithDir(r.args, link) + " --reference-dir " + reference},
        {reference + "/.", std::string(VLP_EXE) + " " + WithDir(r.args, reference + "/.") + " --reference-dir " + link},
    };
    for (const Case& c : cases) {
      std::string out, err;
      EXPECT_EQ(vlp::test_support::RunCommand(c.command, &out, &err), 2) << c.command;
      EXPECT_TRUE(OneErrorLine(err, c.out_dir + ": holds an input of this run (" + c.out_dir + "/seed00")) << c.command << ": " << err;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      EXPECT_EQ(out, "") << c.command;  // no work done
      EXPECT_TRUE(Snapshot(data) == before) << c.command << ": the data changed";
    }
  }
  // A hard link to a reference table, named like the output it would become.
  const std::string dir = TempPath("hard_linked_reference/");
  fs::create_directories(dir);
  fs::create_hard_link(reference + "/seed000_table2_fdma_iq_10bit.csv", dir + "seed000_table2_fdma_iq_10bit.csv");
  std::string err;
  EXPECT_EQ(RunVlp(WithDir(Reproductions()[0].args, dir) + " --reference-dir " + reference, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, dir + ": holds an input of this run (" + dir + "seed000_table2_fdma_iq_10bit.csv, the same file as " +
                                    reference + "/seed000_table2_fdma_iq_10bit.csv)"))
      << err;
  EXPECT_TRUE(Snapshot(data) == before) << "the data changed";
}

TEST(CliOutput, ASymlinkedOutputWritesItsTargetAndKeepsTheLink) {
  for (const Writer& w : FileWriters()) {
    const std::string target = WriteTempFile("link_target", "old\n");
    const std::string link = TempPath("out_link");
    fs::remove(link);
    fs::create_symlink(target, link);
    const std::string reference = TempPath("reference_output");
    std::string err;
    ASSERT_EQ(RunVlp(With(w.args, reference), &err), 0) << w.name << ": " << err;
    ASSERT_EQ(RunVlp(With(w.args, link), &err), 0) << w.name << ": " << err;
    EXPECT_TRUE(IsSymlink(link)) << w.name;
    EXPECT_EQ(fs::read_symlink(link), target) << w.name;
    EXPECT_EQ(Comparable(ReadFile(target), w.exact), Comparable(ReadFile(reference), w.exact)) << w.name;
  }
  // A dangling link: its target is created.
  const std::string link = TempPath("dangling_link");
  const std::string target = TempPath("not_yet_there.csv");
  fs::create_symlink(target, link);
  ASSERT_EQ(RunVlp("locate " + Files().impacts + " --calib " + Files().calib + " --out " + link), 0);
  EXPECT_TRUE(IsSymlink(link));
  EXPECT_EQ(ReadFile(target), ReadFile(Files().fixes));
}

TEST(CliOutput, AFifoAndDevNullAreWrittenThrough) {
  for (const Writer& w : FileWriters()) {
    const std::string fifo = TempPath("out_fifo");
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string reference = TempPath("reference_output");
    const std::string through = TempPath("through_fifo");
    std::string err;
    ASSERT_EQ(RunVlp(With(w.args, reference), &err), 0) << w.name << ": " << err;
    ASSERT_EQ(vlp::test_support::RunCommand("{ cat " + fifo + " > " + through + " & " + std::string(VLP_EXE) + " " +
                                                With(w.args, fifo) + "; status=$?; wait; exit $status; }",
                                            nullptr, &err),
              0)
        << w.name << ": " << err;
    EXPECT_TRUE(fs::is_fifo(fifo)) << w.name;
    EXPECT_EQ(Comparable(ReadFile(through), w.exact), Comparable(ReadFile(reference), w.exact)) << w.name;
    ASSERT_EQ(RunVlp(With(w.args, "/dev/null"), &err), 0) << w.name << ": " << err;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
  }
}

TEST(CliOutput, AnOutputDirectoryIsRefusedBeforeAnyWork) {
  const std::string dir = TempPath("an_output_dir");
  fs::create_directories(dir);
  for (const Writer& w : FileWriters()) {
    std::string err;
    EXPECT_EQ(RunVlp(With(w.args, dir), &err), 2) << w.name;
    EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << w.name << ": " << err;
  }
  // Before the inputs are even read: a missing input is not what it reports.
  std::string err;
  EXPECT_EQ(RunVlp("decode " + TempPath("no_such.uart") + " --out " + dir, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << err;
  EXPECT_EQ(RunVlp("locate " + TempPath("no_such.csv") + " --calib " + TempPath("no_such.toml") + " --out " + dir, &err), 2);
  EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << err;
}

TEST(CliOutput, ABadInputLeavesTheOldOutputAsItWas) {
  const Chain& c = Files();
  const std::string garbage = WriteTempFile("garbage.bin", std::string(600, '\x55'));
  const std::string bad_csv = WriteTempFile("bad.csv", "window,t_s,emitter\n0,0,1\n0,x\n");
  const std::string bad_toml = WriteTempFile("bad.toml", "[receiver\n");
  const std::vector<std::string> runs = {
      "decode " + garbage + " --out OUT",
      "decode --candump " + garbage + " --out OUT",
      "replay " + garbage + " --config " + c.receiver + " --out OUT",
      "replay " + c.capture + " --config " + bad_toml + " --out OUT",
      "calibrate --from-replay " + bad_csv + " --truth " + c.truth + " --site " + c.site + " --out OUT",
      "calibrate " + bad_csv + " --site " + c.site + " --out OUT",
      "locate " + bad_csv + " --calib " + c.calib + " --out OUT",
      "locate " + c.impacts + " --calib " + bad_toml + " --out OUT",
  };
  const std::string dir = TempPath("keep/");
  fs::create_directories(dir);
  for (const std::string& run : runs) {
    const std::string out = dir + "old.csv";
    { std::ofstream(out) << "old content\n"; }
    std::string err;
    EXPECT_EQ(RunVlp(With(run, out), &err), 2) << run;
    EXPECT_EQ(ReadFile(out), "old content\n") << run;
    size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u) << run << ": a temp file left behind";
  }
  // simulate: a bad scenario leaves an earlier run's files.
  const std::string sim = TempPath("sim_keep/");
  fs::create_directories(sim);
  { std::ofstream(sim + "truth.csv") << "old truth\n"; }
  std::string err;
  EXPECT_EQ(RunVlp("simulate " + bad_toml + " --out-dir " + sim, &err), 2);
  EXPECT_EQ(ReadFile(sim + "truth.csv"), "old truth\n");
}

TEST(CliOutput, ReplacedFilesKeepTheirPermissionsAndNewOnesFollowTheUmask) {
  const Chain& c = Files();
  const std::string out = WriteTempFile("mode.csv", "old\n");
  ASSERT_EQ(::chmod(out.c_str(), 0640), 0);
  ASSERT_EQ(RunVlp("locate " + c.impacts + " --calib " + c.calib + " --out " + out), 0);
  EXPECT_EQ(fs::status(out).permissions(), fs::perms(0640));
  const std::string fresh = TempPath("fresh.csv");
  ASSERT_EQ(vlp::test_support::RunCommand("umask 027; " + std::string(VLP_EXE) + " locate " + c.impacts + " --calib " +
                                          c.calib + " --out " + fresh),
            0);
  EXPECT_EQ(fs::status(fresh).permissions(), fs::perms(0640));
}

std::string WithBom(const std::string& name, const std::string& path) {
  return WriteTempFile(name, "\xEF\xBB\xBF" + ReadFile(path));
}

TEST(CliInput, AUtf8BomIsAcceptedByEveryCsvReader) {
  const Chain& c = Files();
  std::string err, out, expected;
  // locate's impacts
  ASSERT_EQ(RunVlp("locate " + WithBom("bom_impacts.csv", c.impacts) + " --calib " + c.calib, &err, &out), 0) << err;
  EXPECT_EQ(out, ReadFile(c.fixes));
  // accuracy's fixes and truth
  ASSERT_EQ(RunVlp("accuracy " + c.fixes + " --truth " + c.truth, &err, &expected), 0) << err;
  ASSERT_EQ(RunVlp("accuracy " + WithBom("bom_fixes.csv", c.fixes) + " --truth " + WithBom("bom_truth.csv", c.truth), &err,
                &out),
            0)
      << err;
  EXPECT_EQ(out, expected);
  // calibrate's replay + truth and its OBS.csv
  const std::string obs = TempPath("obs.csv");
  ASSERT_EQ(RunVlp("calibrate --from-replay " + WithBom("bom_replay.csv", c.impacts) + " --truth " +
                    WithBom("bom_truth2.csv", c.truth) + " --site " + c.site + " --out " + TempPath("bom_calib.toml") +
                    " --write-obs " + obs,
                &err),
            0)
      << err;
  EXPECT_EQ(Comparable(ReadFile(TempPath("bom_calib.toml")), false), Comparable(ReadFile(c.calib), false));
  ASSERT_EQ(RunVlp("calibrate " + WithBom("bom_obs.csv", obs) + " --site " + c.site + " --out " +
                    TempPath("bom_obs_calib.toml"),
                &err),
            0)
      << err;
  // decode's and live's candump logs: tests/host/live/cli_output_test.cpp
}

TEST(CliInput, ADirectoryInputSaysSo) {
  const Chain& c = Files();
  const std::string dir = TempPath("input_dir");
  fs::create_directories(dir);
  const std::vector<std::string> runs = {
      "decode " + dir,
      "decode --candump " + dir,
      "replay " + c.capture + " --config " + dir,
      "locate " + dir + " --calib " + c.calib,
      "locate " + c.impacts + " --calib " + dir,
      "accuracy " + dir + " --truth " + c.truth,
      "accuracy " + c.fixes + " --truth " + dir,
      "calibrate " + dir + " --site " + c.site + " --out " + TempPath("x.toml"),
      "calibrate --from-replay " + c.impacts + " --truth " + c.truth + " --site " + dir + " --out " + TempPath("x.toml"),
      "simulate " + dir + " --out-dir " + TempPath("sim_dir_input"),
  };
  for (const std::string& run : runs) {
    std::string err;
    EXPECT_EQ(RunVlp(run, &err), 2) << run;
    EXPECT_TRUE(OneErrorLine(err, dir + ": is a directory")) << run << ": " << err;
  }
}

// The errno text tells a missing file from an unreadable one. The tests run
// as root, who reads any file: the unreadable case drops the capabilities
// that let root ignore file modes (setpriv, util-linux).
TEST(CliInput, OpenErrorsSayWhy) {
  const Chain& c = Files();
  const std::string missing = TempPath("missing_input");
  const std::string locked = WriteTempFile("locked_input", ReadFile(c.impacts));
  ASSERT_EQ(::chmod(locked.c_str(), 0), 0);
  const std::string as_user =
      ::geteuid() == 0 ? "setpriv --inh-caps=-dac_override,-dac_read_search "
                         "--bounding-set=-dac_override,-dac_read_search "
                       : "";
  const std::vector<std::string> runs = {
      "decode IN",
      "decode --candump IN",
      "replay " + c.capture + " --config IN",
      "locate IN --calib " + c.calib,
      "locate " + c.impacts + " --calib IN",
      "accuracy IN --truth " + c.truth,
      "calibrate IN --site " + c.site + " --out " + TempPath("y.toml"),
      "calibrate --from-replay " + c.impacts + " --truth IN --site " + c.site + " --out " + TempPath("y.toml"),
      "simulate IN --out-dir " + TempPath("sim_errno"),
  };
  for (std::string run : runs) {
    const size_t at = run.find("IN");
    std::string err;
    EXPECT_EQ(RunVlp(std::string(run).replace(at, 2, missing), &err), 2) << run;
    EXPECT_TRUE(OneErrorLine(err, missing + ": cannot open: No such file or directory")) << run << ": " << err;
    EXPECT_EQ(vlp::test_support::RunCommand(as_user + VLP_EXE + " " + std::string(run).replace(at, 2, locked),
                                            nullptr, &err),
              2)
        << run;
    EXPECT_TRUE(OneErrorLine(err, locked + ": cannot open: Permission denied")) << run << ": " << err;
  }
}

}  // namespace
