// What a command-line user expects of every `vlp` subcommand, through the
// executable: usage errors exit 2 with one "vlp: error:" line, --version,
// numeric flags checked (negative counts, NaN, inf, ranges printed readably),
// help showing defaults, renamed flags' old spellings hidden but working,
// progress only on a terminal (util-linux `script` gives one) and not with
// --quiet, decode's warning cap, --format csv|json of boundaries and accuracy
// (JSON read back by python3), no negative zero, calib.toml's integer ids.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/temp_path.h"

namespace {

using vlp::test_support::RunCommand;
using vlp::test_support::TempPath;
using vlp::test_support::WriteTempFile;

const std::string kVlp = VLP_EXE;

int Vlp(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
  return RunCommand(kVlp + " " + args, out, err);
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t Lines(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// One line, "vlp: error: " first.
void ExpectOneErrorLine(const std::string& err, const std::string& context) {
  EXPECT_EQ(err.rfind("vlp: error: ", 0), 0u) << context << ": " << err;
  EXPECT_EQ(Lines(err), 1u) << context << ": " << err;
}

// Runs `vlp ARGS` on a pseudo-terminal (util-linux script): stdout and stderr
// both reach the terminal, whose text is returned.
std::string OnTerminal(const std::string& args) {
  std::string out;
  EXPECT_EQ(RunCommand(std::string(VLP_SCRIPT_EXE) + " -qec '" + kVlp + " " + args + "' /dev/null", &out), 0)
      << args << "\n" << out;
  return out;
}

// The bundled scenario with 1 window per position (12 windows, 0.12 s).
const std::string& SmallScenario() {
  static const std::string path = [] {
    std::string text = Read(std::string(VLP_SOURCE_DIR) + "/scenarios/default.toml");
    text = std::regex_replace(text, std::regex("windows = 10"), "windows = 1");
    return WriteTempFile("small.toml", text);
  }();
  return path;
}

// simulate -> replay -> calibrate -> locate on SmallScenario(), once per process.
struct Pipeline {
  std::string dir, impacts, calib, fixes, calibrate_out;
};
const Pipeline& RunPipeline() {
  static const Pipeline p = [] {
    Pipeline p;
    p.dir = TempPath("pipeline");
    p.impacts = p.dir + "/impacts.csv";
    p.calib = p.dir + "/calib.toml";
    p.fixes = p.dir + "/fixes.csv";
    std::string err;
    EXPECT_EQ(Vlp("simulate " + SmallScenario() + " --out-dir " + p.dir, nullptr, &err), 0) << err;
    EXPECT_EQ(Vlp("replay " + p.dir + "/capture.wav --config " + p.dir + "/receiver.toml --out " + p.impacts, nullptr,
                  &err),
              0)
        << err;
    EXPECT_EQ(Vlp("calibrate --from-replay " + p.impacts + " --truth " + p.dir + "/truth.csv --max-positions 6 --site " +
                      std::string(VLP_SOURCE_DIR) + "/scenarios/default-site.toml --out " + p.calib,
                  &p.calibrate_out, &err),
              0)
        << err;
    EXPECT_EQ(Vlp("locate " + p.impacts + " --calib " + p.calib + " --level --out " + p.fixes, nullptr, &err), 0) << err;
    return p;
  }();
  return p;
}

// ---- usage errors, --help, --version

TEST(CliUsage, UnknownOptionIsExitTwoAndOneLine) {
  std::string err;
  EXPECT_EQ(Vlp("simulate " + SmallScenario() + " --out-dir x --frobnicate", nullptr, &err), 2);
  ExpectOneErrorLine(err, "unknown option");
  EXPECT_NE(err.find("--frobnicate"), std::string::npos) << err;
  // Where a subcommand is missing too: the unknown option is what is named.
  EXPECT_EQ(Vlp("--frobnicate", nullptr, &err), 2);
  EXPECT_EQ(err, "vlp: error: unknown option '--frobnicate' of vlp\n");
  EXPECT_EQ(Vlp("reproduce --frobnicate", nullptr, &err), 2);
  EXPECT_EQ(err, "vlp: error: unknown option '--frobnicate' of vlp reproduce\n");
  EXPECT_EQ(Vlp("reproduce multiple-access-mai --frobnicate", nullptr, &err), 2);  // --out-dir missing as well
  EXPECT_EQ(err, "vlp: error: unknown option '--frobnicate' of vlp reproduce multiple-access-mai\n");
}

TEST(CliUsage, MissingArgumentOrValueIsExitTwo) {
  std::string err;
  EXPECT_EQ(Vlp("simulate --out-dir x", nullptr, &err), 2);
  ExpectOneErrorLine(err, "missing positional");
  EXPECT_NE(err.find("scenario"), std::string::npos) << err;
  EXPECT_EQ(Vlp("accuracy fixes.csv --truth", nullptr, &err), 2);
  ExpectOneErrorLine(err, "missing value");
  EXPECT_NE(err.find("--truth"), std::string::npos) << err;
  EXPECT_EQ(Vlp("reproduce multiple-access-mai --trials 1", nullptr, &err), 2);
  ExpectOneErrorLine(err, "missing required --out-dir");
  EXPECT_NE(err.find("--out-dir is required"), std::string::npos) << err;
}

TEST(CliUsage, UnknownSubcommandSaysSo) {
  std::string err;
  EXPECT_EQ(Vlp("frobnicate", nullptr, &err), 2);
  ExpectOneErrorLine(err, "unknown subcommand");
  EXPECT_NE(err.find("unknown subcommand 'frobnicate' of vlp (one of: "), std::string::npos) << err;
  EXPECT_NE(err.find("simulate"), std::string::npos) << err;
  EXPECT_EQ(Vlp("reproduce seed999 --out-dir x", nullptr, &err), 2);
  ExpectOneErrorLine(err, "unknown reproduction");
  EXPECT_NE(err.find("unknown subcommand 'seed999' of vlp reproduce"), std::string::npos) << err;
  // The old names work but are not offered.
  EXPECT_EQ(err.find("seed002"), std::string::npos) << err;
  EXPECT_NE(err.find("optical-boundaries"), std::string::npos) << err;
  EXPECT_EQ(Vlp("", nullptr, &err), 2);
  ExpectOneErrorLine(err, "no subcommand");
}

// A reproduction's old name (seed000-*, seed002, seed003) still runs it, with a
// note naming the new one; --help lists only the new names.
TEST(CliUsage, OldReproductionNamesWorkWithANote) {
  std::string out, err;
  EXPECT_EQ(Vlp("reproduce seed000-mai --help", &out, &err), 0);
  EXPECT_NE(out.find("--trials INT:count >= 1=20"), std::string::npos) << out;
  EXPECT_NE(err.find("vlp: note: 'vlp reproduce seed000-mai' is now 'vlp reproduce multiple-access-mai'"),
            std::string::npos) << err;
  EXPECT_EQ(Vlp("reproduce seed003 --out d --runs 0", nullptr, &err), 2);
  EXPECT_NE(err.find("'vlp reproduce seed003' is now 'vlp reproduce weak-calibration'"), std::string::npos) << err;
  EXPECT_NE(err.find("vlp: error: --runs"), std::string::npos) << err;
  EXPECT_EQ(Vlp("reproduce --help", &out), 0);
  for (const char* name : {"multiple-access-all", "optical-boundaries", "weak-calibration"})
    EXPECT_NE(out.find(name), std::string::npos) << name << "\n" << out;
  EXPECT_EQ(out.find("\n  seed00"), std::string::npos) << out;  // a subcommand name starts a line
}

TEST(CliUsage, HelpExitsZeroAndShowsDefaults) {
  std::string out;
  EXPECT_EQ(Vlp("--help", &out), 0);
  EXPECT_NE(out.find("simulate"), std::string::npos);
  EXPECT_EQ(Vlp("boundaries --help", &out), 0);
  // CLI11 prints "TYPE:CHECK=DEFAULT"; a required option has no default to show.
  for (const char* shown : {"--min-pdr FLOAT:in (0, 1)=0.8", "--fov-deg FLOAT:in (0, 90]=90", "=text",
                            "--half-angle-deg FLOAT:in (0, 90) REQUIRED", "--tilt-deg FLOAT:in [-90, 90]=[0]"})
    EXPECT_NE(out.find(shown), std::string::npos) << shown << "\n" << out;
  EXPECT_EQ(Vlp("live --help", &out), 0);
  EXPECT_NE(out.find("--baud INT:count >= 1=921600"), std::string::npos) << out;
  EXPECT_NE(out.find("--can-base UINT:count >= 0=256"), std::string::npos) << out;  // 0x100
  EXPECT_NE(out.find("--duration-s FLOAT:>= 0=0"), std::string::npos) << out;
  EXPECT_EQ(Vlp("reproduce multiple-access-mai --help", &out), 0);
  EXPECT_NE(out.find("--trials INT:count >= 1=20"), std::string::npos) << out;  // this table's
  EXPECT_EQ(out.find("--out-dir TEXT="), std::string::npos) << out;  // required: no default shown
}

TEST(CliUsage, VersionPrintsTheVersionAndGitRevision) {
  std::string out, err;
  EXPECT_EQ(Vlp("--version", &out, &err), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(std::string("^vlp ") + VLP_PROJECT_VERSION +
                                                R"( \(git ([0-9a-f]{7,}(-dirty)?|v?[0-9][^ )]*|unknown)\)\n$)")))
      << out;
  // Anything beside it is a usage error, not ignored.
  for (const char* args : {"--version extra", "extra --version"}) {
    EXPECT_EQ(Vlp(args, &out, &err), 2) << args;
    EXPECT_EQ(err, "vlp: error: --version takes no other arguments, got 'extra'\n") << args;
    EXPECT_EQ(out, "") << args;
  }
}

// A reproduction's --out-dir that is a file, or under one: one line naming it.
TEST(CliUsage, AnOutputFolderThatIsAFileSaysSo) {
  const std::string file = WriteTempFile("not_a_folder", "keep\n");
  for (const char* run : {"multiple-access-mai --trials 1 --no-plots", "multiple-access-table2 --trials 1 --no-plots",
                          "weak-calibration --runs 1 --starts 1 --ga-script '' --plot-script ''",
                          "optical-boundaries --points 2000 --radius-step-mm 50"}) {
    std::string err;
    EXPECT_EQ(Vlp(std::string("reproduce ") + run + " --out-dir " + file, nullptr, &err), 2) << run;
    EXPECT_EQ(err, "vlp: error: " + file + ": is not a directory\n") << run;
    EXPECT_EQ(Vlp(std::string("reproduce ") + run + " --out-dir " + file + "/sub", nullptr, &err), 2) << run;
    EXPECT_EQ(err, "vlp: error: " + file + "/sub: cannot create directory: Not a directory\n") << run;
    EXPECT_EQ(Read(file), "keep\n") << run;
  }
}

// ---- numeric flags

struct BadValue {
  std::string args;  // a command line that reaches the check
  std::string flag;  // named in the error
  std::string says;  // in the error
};

TEST(CliNumbers, NegativeCountsNanInfAndRangesAreRejectedReadably) {
  const std::string scenario = SmallScenario();
  const std::string link = "boundaries --half-angle-deg 38 --power-w 0.055 --area-m2 1e-4 --height-m 1 ";
  const std::vector<BadValue> cases = {
      // counts (CLI11 alone wraps "-3" into 2^64 - 3 for an unsigned)
      {"live --uart-file u.bin --calib c.toml --max-windows -3", "--max-windows", "count >= 0, got -3"},
      {"accuracy f.csv --truth t.csv --skip-positions -1", "--skip-positions", "count >= 0, got -1"},
      {"decode s.bin --can-base -1", "--can-base", "count >= 0"},
      {"calibrate o.csv --site s.toml --out c.toml --max-positions -2", "--max-positions", "count >= 0"},
      {"reproduce multiple-access-mai --out-dir d --trials 0", "--trials", "count >= 1, got 0"},
      {"reproduce multiple-access-mai --out-dir d --threads -1", "--threads", "count >= 0"},
      {link + "--noise-variance 1e-12 --packet-bits 4,-12", "--packet-bits", "count >= 1, got -12"},
      {"live --uart-file u.bin --calib c.toml --max-windows 2.5", "--max-windows", "not a whole number"},
      // -1 is no epoch line; below it is no line number either
      {"live --uart-file u.bin --calib c.toml --sync-line -7", "--sync-line", "count >= -1, got -7"},
      // NaN and inf (CLI::Range lets NaN through)
      {"locate i.csv --calib c.toml --yaw-deg nan", "--yaw-deg", "finite number, got nan"},
      {"locate i.csv --calib c.toml --height-mm inf", "--height-mm", "finite number, got inf"},
      {link + "--noise-variance nan", "--noise-variance", "finite number, got nan"},
      {link + "--noise-variance 1e-12 --tilt-deg 0,-inf", "--tilt-deg", "finite number, got -inf"},
      {link + "--q-factor 4.5,nan,0.1,1e-5", "--q-factor", "finite number, got nan"},
      {"replay c.wav --config r.toml --sample-rate-hz inf", "--sample-rate-hz", "finite number"},
      {"live --uart-file u.bin --calib c.toml --duration-s nan", "--duration-s", "finite number"},
      {"calibrate o.csv --site s.toml --out c.toml --z-sigma-mm inf", "--z-sigma-mm", "finite number"},
      // ranges, printed with %g (no 300-digit DBL_MAX)
      {link + "--noise-variance 1e-12 --min-pdr 1.5", "--min-pdr", "must be in (0, 1), got 1.5"},
      {"boundaries --half-angle-deg 95 --power-w 0.055 --area-m2 1e-4 --height-m 1 --noise-variance 1e-12",
       "--half-angle-deg", "must be in (0, 90), got 95"},
      {link + "--noise-variance -1e-12", "--noise-variance", "must be > 0, got -1e-12"},
      {"live --uart-file u.bin --calib c.toml --duration-s -1", "--duration-s", "must be >= 0, got -1"},
      {"locate i.csv --calib c.toml --max-incidence-deg 90", "--max-incidence-deg", "must be in (0, 90), got 90"},
      {"replay c.wav --config r.toml --sample-rate-hz 0", "--sample-rate-hz", "must be > 0, got 0"},
  };
  for (const BadValue& c : cases) {
    std::string err;
    EXPECT_EQ(Vlp(c.args, nullptr, &err), 2) << c.args;
    ExpectOneErrorLine(err, c.args);
    EXPECT_NE(err.find(c.flag), std::string::npos) << c.args << ": " << err;
    EXPECT_NE(err.find(c.says), std::string::npos) << c.args << ": " << err;
    EXPECT_LT(err.size(), 200u) << err;
  }
}

// ---- renamed flags: the new spelling in help, the old one hidden and working

TEST(CliRenamed, OldSpellingsAreHiddenAliases) {
  std::string out, err;
  EXPECT_EQ(Vlp("reproduce multiple-access-mai --help", &out), 0);
  EXPECT_NE(out.find("--out-dir"), std::string::npos) << out;
  EXPECT_EQ(out.find("--out "), std::string::npos) << out;
  EXPECT_EQ(Vlp("live --help", &out), 0);
  EXPECT_NE(out.find("--duration-s"), std::string::npos) << out;
  EXPECT_EQ(out.find("--duration "), std::string::npos) << out;
  EXPECT_EQ(Vlp("replay --help", &out), 0);
  EXPECT_NE(out.find("--sample-rate-hz"), std::string::npos) << out;
  EXPECT_EQ(out.find("--sample-rate "), std::string::npos) << out;

  // The old spellings still run, with the same checks.
  const std::string dir = TempPath("old_out");
  EXPECT_EQ(Vlp("reproduce multiple-access-mai --trials 1 --no-plots --quiet --out " + dir, &out, &err), 0) << err;
  EXPECT_NE(Read(dir + "/seed000_mai_pic.csv").find('\n'), std::string::npos) << out;
  const Pipeline& p = RunPipeline();
  EXPECT_EQ(Vlp("replay " + p.dir + "/capture.wav --config " + p.dir + "/receiver.toml --sample-rate 1000000", &out,
                &err),
            0)
      << err;
  EXPECT_EQ(Read(p.impacts), out);
  EXPECT_EQ(Vlp("replay " + p.dir + "/capture.wav --config " + p.dir + "/receiver.toml --sample-rate 2000000", &out,
                &err),
            2);  // reaches the capture's own check (the WAV says 1 MHz)
  EXPECT_EQ(Vlp("live --uart-file u.bin --calib c.toml --duration nan", nullptr, &err), 2);
  EXPECT_NE(err.find("finite number"), std::string::npos) << err;
  EXPECT_EQ(Vlp("live --uart-file u.bin --calib c.toml --duration 1 --duration-s 1", nullptr, &err), 2);
  ExpectOneErrorLine(err, "both spellings");
  EXPECT_NE(err.find("--duration-s and its old spelling --duration were both given"), std::string::npos) << err;
  EXPECT_EQ(Vlp("reproduce weak-calibration --help", &out), 0);
  EXPECT_EQ(out.find("--psd-pincushion "), std::string::npos) << out;
  EXPECT_EQ(out.find("--out "), std::string::npos) << out;
  EXPECT_EQ(Vlp("reproduce weak-calibration --out d --psd-pincushion inf", nullptr, &err), 2);
  EXPECT_NE(err.find("--psd-pincushion"), std::string::npos) << err;
  EXPECT_NE(err.find("finite number"), std::string::npos) << err;
}

// ---- progress on stderr: a terminal only, not with --quiet

TEST(CliProgress, OnATerminalOnly) {
  const std::string scenario = SmallScenario();
  const std::string dir = TempPath("progress");
  const std::string simulate = "simulate " + scenario + " --out-dir " + dir;
  EXPECT_NE(OnTerminal(simulate).find("\rsimulate: 100% (12/12 windows)\r\n"), std::string::npos);
  EXPECT_EQ(OnTerminal(simulate + " --quiet").find("simulate: "), std::string::npos);
  EXPECT_EQ(OnTerminal("--quiet " + simulate).find("simulate: "), std::string::npos);
  // stderr a file (on a terminal otherwise): no progress in it.
  const std::string log = TempPath("progress.log");
  EXPECT_EQ(OnTerminal(simulate + " 2>" + log).find("simulate: "), std::string::npos);
  EXPECT_EQ(Read(log), "");
  std::string err;
  EXPECT_EQ(Vlp(simulate, nullptr, &err), 0);
  EXPECT_EQ(err, "");

  const std::string replay = "replay " + dir + "/capture.wav --config " + dir + "/receiver.toml --out " + dir + "/i.csv";
  EXPECT_NE(OnTerminal(replay).find("\rreplay: 100% (120000/120000 frames)"), std::string::npos);
  EXPECT_EQ(OnTerminal(replay + " -q").find("replay: "), std::string::npos);
  const std::string calibrate = "calibrate --from-replay " + dir + "/i.csv --truth " + dir +
                                "/truth.csv --max-positions 6 --site " + VLP_SOURCE_DIR +
                                "/scenarios/default-site.toml --out " + dir + "/calib.toml";
  EXPECT_TRUE(std::regex_search(OnTerminal(calibrate), std::regex("\rcalibrate: 100% \\(([0-9]+)/\\1 starts\\)")));
  EXPECT_EQ(OnTerminal(calibrate + " --quiet").find("calibrate: "), std::string::npos);
  const std::string reproduce = "reproduce multiple-access-mai --trials 1 --no-plots --out-dir " + dir + "/mai";
  EXPECT_NE(OnTerminal(reproduce).find("\rreproduce: MAI: 100% (9/9 jobs)"), std::string::npos);
  EXPECT_EQ(OnTerminal(reproduce + " --quiet").find("reproduce: MAI"), std::string::npos);
}

// ---- the warning cap

TEST(CliWarnings, DecodeOfGarbageIsCappedWithACount) {
  std::mt19937 rng(7);
  std::string garbage(1 << 20, '\0');
  for (char& c : garbage) c = static_cast<char>(rng() % 64 == 0 ? 0 : rng());  // many "frames"
  const std::string path = WriteTempFile("garbage.bin", garbage);
  std::string err;
  EXPECT_EQ(Vlp("decode " + path + " --out " + TempPath("garbage.csv"), nullptr, &err), 2);
  EXPECT_LE(Lines(err), 23u) << err;
  const std::smatch m = [&] {
    std::smatch match;
    std::regex_search(err, match, std::regex(R"(\.\.\. and ([0-9]+) more warnings \(([0-9]+) in all\))"));
    return match;
  }();
  ASSERT_EQ(m.size(), 3u) << err;
  EXPECT_GT(std::stoul(m[1]), 1000u) << err;
  EXPECT_EQ(std::stoul(m[2]), std::stoul(m[1]) + 20) << err;
  EXPECT_NE(err.find("vlp: error: "), std::string::npos) << err;  // and the run still fails
}

// ---- --format csv|json, read back by python3

std::string Python(const std::string& program, const std::string& input_path) {
  std::string out, err;
  EXPECT_EQ(RunCommand("/usr/bin/python3 -c '" + program + "' < " + input_path, &out, &err), 0) << err;
  return out;
}

TEST(CliFormat, BoundariesCsvAndJson) {
  const std::string link =
      "boundaries --half-angle-deg 38 --power-w 0.055 --area-m2 1e-4 --height-m 1 "
      "--q-factor 4.575,0.28128,0.175,10.23e-6 --packet-bits 4,12 --tilt-deg 0,12";
  std::string text, csv, json, err;
  ASSERT_EQ(Vlp(link, &text, &err), 0) << err;
  ASSERT_EQ(Vlp(link + " --format csv", &csv, &err), 0) << err;
  ASSERT_EQ(Vlp(link + " --format json", &json, &err), 0) << err;
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "packet_bits,tilt_deg,required_snr_db,threshold_angle_deg,footprint_radius_m");
  EXPECT_EQ(Lines(csv), 5u) << csv;
  const std::string csv_path = WriteTempFile("boundaries.csv", csv);
  const std::string json_path = WriteTempFile("boundaries.json", json);
  // The same rows whichever the format: python's csv and json against each other and the text table.
  const std::string from_csv = Python(
      "import csv,sys\nfor r in csv.DictReader(sys.stdin): "
      "print(r[\"packet_bits\"], r[\"tilt_deg\"], r[\"threshold_angle_deg\"], r[\"footprint_radius_m\"])",
      csv_path);
  const std::string from_json = Python(
      "import json,sys\nd=json.load(sys.stdin)\nassert d[\"noise_variance\"] > 0\n"
      "for r in d[\"rows\"]: print(r[\"packet_bits\"], \"%.1f\" % r[\"tilt_deg\"], \"%.2f\" % r[\"threshold_angle_deg\"], "
      "\"%.3f\" % r[\"footprint_radius_m\"])",
      json_path);
  EXPECT_EQ(Lines(from_csv), 4u) << from_csv;
  EXPECT_EQ(from_csv, from_json);
  std::istringstream rows(from_csv);
  std::string bits, tilt, angle, radius;
  while (rows >> bits >> tilt >> angle >> radius)
    EXPECT_TRUE(std::regex_search(text, std::regex("\n" + bits + " +" + tilt + " +[0-9.]+ +" + angle + " +" + radius)))
        << text << bits << " " << angle;
  // No threshold angle: an empty CSV cell, JSON null.
  const std::string weak = "boundaries --half-angle-deg 38 --power-w 1e-9 --area-m2 1e-4 --height-m 1 "
                           "--noise-variance 1e-6 --packet-bits 12";
  ASSERT_EQ(Vlp(weak + " --format json", &json, &err), 0) << err;
  EXPECT_EQ(Python("import json,sys\nprint(json.load(sys.stdin)[\"rows\"][0][\"threshold_angle_deg\"])",
                   WriteTempFile("weak.json", json)),
            "None\n");
  EXPECT_EQ(Vlp("boundaries --format xml", nullptr, &err), 2);
  ExpectOneErrorLine(err, "bad format");
}

TEST(CliFormat, AccuracyCsvAndJson) {
  // Two positions, errors 5 mm (3-4-5) and 0 mm in xy, 2 mm in z, yaw 1 deg off (across +-180).
  const std::string truth = WriteTempFile(
      "truth.csv", "window,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg\n0,0,0,0,179.5\n0,0,0,0,179.5\n1,100,0,0,0\n");
  const std::string fixes = WriteTempFile(
      "fixes.csv", "window,x_mm,y_mm,z_mm,yaw_deg,status\n0,3,4,0,-179.5,ok\n1,100,0,2,0,ok\n");
  std::string json, csv, err;
  ASSERT_EQ(Vlp("accuracy " + fixes + " --truth " + truth + " --format json", &json, &err), 0) << err;
  EXPECT_EQ(Python("import json,sys\nd=json.load(sys.stdin)\nprint(d[\"windows\"], d[\"positions\"], d[\"without_fix\"])\n"
                   "for r in d[\"rows\"]: print(r[\"error\"], r[\"unit\"], r[\"mean\"], r[\"max\"], r[\"count\"])",
                   WriteTempFile("accuracy.json", json)),
            "2 2 0\nxy mm 2.5 5.0 2\nxyz mm 3.5 5.0 2\nyaw deg 0.5 1.0 2\n");
  ASSERT_EQ(Vlp("accuracy " + fixes + " --truth " + truth + " --format csv", &csv, &err), 0) << err;
  EXPECT_EQ(csv,
            "error,unit,mean,std,max,count\n"
            "xy,mm,2.500,3.536,5.000,2\n"  // sample std (n - 1)
            "xyz,mm,3.500,2.121,5.000,2\n"
            "yaw,deg,0.500,0.707,1.000,2\n");
}

// ---- no negative zero; calib.toml ids

// A number printed as minus zero: "-0", "-0.000", "-0.0e+00" as a whole field.
bool HasNegativeZero(const std::string& text) {
  return std::regex_search(text, std::regex(R"((^|[\s,:=\[(])-0(\.0*)?([eE][-+]?[0-9]+)?($|[\s,\])]))"));
}

TEST(CliNumbers, NoNegativeZeroInOutput) {
  std::string out, err;
  const std::string link = "boundaries --half-angle-deg 38 --power-w 0.055 --area-m2 1e-4 --height-m 1 "
                           "--noise-variance 1e-12 --tilt-deg -0,-0.001 --gain-db -0";
  for (const char* format : {"text", "csv", "json"}) {
    ASSERT_EQ(Vlp(link + " --format " + format, &out, &err), 0) << err;
    EXPECT_FALSE(HasNegativeZero(out)) << out;
    EXPECT_NE(out.find("0.0"), std::string::npos) << out;
  }
  EXPECT_TRUE(HasNegativeZero("a,-0.000,b"));  // the check itself finds one
  const Pipeline& p = RunPipeline();
  for (const std::string& file : {p.impacts, p.calib, p.fixes, p.dir + "/truth.csv", p.dir + "/receiver.toml"})
    EXPECT_FALSE(HasNegativeZero(Read(file))) << file;
  EXPECT_FALSE(HasNegativeZero(p.calibrate_out)) << p.calibrate_out;
  ASSERT_EQ(Vlp("accuracy " + p.fixes + " --truth " + p.dir + "/truth.csv --skip-positions 6", &out, &err), 0) << err;
  EXPECT_FALSE(HasNegativeZero(out)) << out;
}

TEST(CliCalibFile, EmitterIdsAreTomlIntegersAndOldFilesStillRead) {
  const Pipeline& p = RunPipeline();
  const std::string calib = Read(p.calib);
  for (const char* id : {"\nid = 1\n", "\nid = 2\n", "\nid = 3\n", "\nid = 4\n"})
    EXPECT_NE(calib.find(id), std::string::npos) << calib;
  EXPECT_EQ(calib.find("id = \""), std::string::npos) << calib;
  EXPECT_EQ(Python("import tomllib,sys\nprint([type(e[\"id\"]).__name__ for e in tomllib.loads(sys.stdin.read())[\"emitter\"]])",
                   p.calib),
            "['int', 'int', 'int', 'int']\n");
  // A file of the previous release (ids as strings) locates the same.
  const std::string old_calib =
      WriteTempFile("old_calib.toml", std::regex_replace(calib, std::regex("\nid = ([0-9]+)\n"), "\nid = \"$1\"\n"));
  ASSERT_NE(Read(old_calib).find("id = \"1\""), std::string::npos);
  std::string out, err;
  ASSERT_EQ(Vlp("locate " + p.impacts + " --calib " + old_calib + " --level", &out, &err), 0) << err;
  EXPECT_EQ(out, Read(p.fixes));
}

}  // namespace
