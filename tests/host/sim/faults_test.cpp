// The simulator's faults (docs/scenario.md "Faults") through `vlp simulate`
// and `vlp replay`: a dark emitter's tone is gone from the capture, occluded
// windows lose the tone, replay's clip count is the bursts', drift moves the
// tone, the impact under a wall reflection sits on truth's centroid; the
// true calibration locates; bad values are one-line errors naming the line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "support/temp_path.h"
#include "support/vlp_command.h"
#include "vlp/common/csv_table.h"

namespace {

using vlp::CsvTable;
using vlp::test_support::RunVlp;
using vlp::test_support::TempPath;

// 1 MS/s, 2000-sample windows, a 16-bit ADC (both rails int16's), a level
// receiver under ceiling emitters.
const char* kHead = R"(
sample_rate_hz = 1000000
window_samples = 2000
seed = 5
[adc]
bits = 16
full_scale_ua = 4.0
[ambient]
dc_ua = 0.4
[noise]
rms_ua = 0.01
)";

const char* kEmitter1 = R"(
[[emitter]]
id = 1
position_mm = [-500.0, -500.0, 3000.0]
frequency_hz = 50000
)";

std::string Emitter2(const std::string& extra) {
  return "[[emitter]]\nid = 2\nposition_mm = [500.0, 400.0, 3000.0]\nfrequency_hz = 70000\n" + extra;
}

std::string Pose(const std::string& xyz, int windows) {
  return "[[pose]]\nposition_mm = [" + xyz + "]\nwindows = " + std::to_string(windows) + "\n";
}

// Simulates `scenario` into TempPath(name)/ and replays it with the receiver.toml
// simulate wrote (or `config`); returns false with the error in *err.
bool SimulateAndReplay(const std::string& name, const std::string& scenario, std::string* err,
                       const std::string& config = "") {
  const std::string dir = TempPath(name);
  std::ofstream(dir + ".toml") << scenario;
  if (RunVlp("simulate " + dir + ".toml --out-dir " + dir + " --true-calib " + dir + "/calib.toml", err) != 0)
    return false;
  const std::string receiver = config.empty() ? dir + "/receiver.toml" : config;
  return RunVlp("replay " + dir + "/capture.wav --config " + receiver + " --out " + dir + "/replay.csv", err) == 0;
}

// (window, emitter) -> row number.
std::map<std::pair<long, long>, size_t> RowsByKey(const CsvTable& t) {
  std::map<std::pair<long, long>, size_t> rows;
  const size_t w = t.Column("window"), e = t.Column("emitter");
  for (size_t r = 0; r < t.num_rows(); ++r) rows[{t.Integer(r, w), t.Integer(r, e)}] = r;
  return rows;
}

double Amplitude(const CsvTable& replay, long window, long emitter) {
  return replay.Number(RowsByKey(replay).at({window, emitter}), replay.Column("amplitude"));
}

TEST(SimulateFaults, ADarkEmitterIsConfiguredButItsToneIsGone) {
  std::string err;
  const std::string lit = std::string(kHead) + kEmitter1 + Emitter2("") + Pose("0, 0, 0", 3);
  const std::string dark = std::string(kHead) + kEmitter1 + Emitter2("dark = true\n") + Pose("0, 0, 0", 3);
  ASSERT_TRUE(SimulateAndReplay("fault_lit", lit, &err)) << err;
  ASSERT_TRUE(SimulateAndReplay("fault_dark", dark, &err)) << err;
  const CsvTable lit_replay = CsvTable::Read(TempPath("fault_lit") + "/replay.csv");
  const CsvTable replay = CsvTable::Read(TempPath("fault_dark") + "/replay.csv");
  const CsvTable truth = CsvTable::Read(TempPath("fault_dark") + "/truth.csv");
  ASSERT_EQ(replay.num_rows(), 6u);  // configured: replay still has its rows
  const auto truth_rows = RowsByKey(truth);
  for (long w = 0; w < 3; ++w) {
    const double on = Amplitude(lit_replay, w, 2), off = Amplitude(replay, w, 2);
    EXPECT_GT(on, 1000.0) << w;
    EXPECT_LT(off, 0.01 * on) << "window " << w << ": the dark emitter's band holds " << off << " LSB";
    EXPECT_NEAR(Amplitude(replay, w, 1), Amplitude(lit_replay, w, 1), 0.02 * Amplitude(lit_replay, w, 1));
    const size_t r = truth_rows.at({w, 2});
    EXPECT_EQ(truth.Text(r, truth.Column("fault")), "dark");
    EXPECT_EQ(truth.Number(r, truth.Column("received_ua")), 0.0);
    EXPECT_TRUE(std::isnan(truth.NumberAllowNan(r, truth.Column("centroid_x_mm"))));
    EXPECT_EQ(truth.Text(truth_rows.at({w, 1}), truth.Column("fault")), "none");
  }
  // The true calibration lists the dark emitter: it is configured.
  EXPECT_NE(vlp::test_support::ReadFile(TempPath("fault_dark") + "/calib.toml").find("\nid = 2\n"), std::string::npos);
}

// Emitter 1 blocked over windows 2-3 and the second half of window 5 (time
// range), emitter 2 while the receiver is in a region (the last 2 windows).
TEST(SimulateFaults, OccludedWindowsLoseTheTone) {
  const std::string scenario = std::string(kHead) + kEmitter1 + Emitter2("") + Pose("0, 0, 0", 6) +
                               Pose("300, 0, 0", 2) +
                               "[[occlusion]]\nemitter = 1\nfrom_s = 0.004\nto_s = 0.008\n"
                               "[[occlusion]]\nemitter = 1\nfrom_s = 0.011\nto_s = 0.012\n"
                               "[[occlusion]]\nemitter = 2\nregion_x_mm = [200, 400]\nregion_y_mm = [-100, 100]\n";
  std::string err;
  ASSERT_TRUE(SimulateAndReplay("fault_occlusion", scenario, &err)) << err;
  const CsvTable replay = CsvTable::Read(TempPath("fault_occlusion") + "/replay.csv");
  const CsvTable truth = CsvTable::Read(TempPath("fault_occlusion") + "/truth.csv");
  const auto rows = RowsByKey(truth);
  const double los1[8] = {1, 1, 0, 0, 1, 0.5, 1, 1};
  const double full1 = Amplitude(replay, 0, 1), full2 = Amplitude(replay, 0, 2);
  for (long w = 0; w < 8; ++w) {
    const size_t r1 = rows.at({w, 1}), r2 = rows.at({w, 2});
    EXPECT_DOUBLE_EQ(truth.Number(r1, truth.Column("los_fraction")), los1[w]) << w;
    EXPECT_EQ(truth.Text(r1, truth.Column("fault")), los1[w] < 1 ? "occluded" : "none") << w;
    const double a1 = Amplitude(replay, w, 1);
    if (los1[w] == 0) {
      EXPECT_LT(a1, 0.01 * full1) << "window " << w;
    } else if (los1[w] == 1 && w < 6) {
      EXPECT_NEAR(a1, full1, 0.02 * full1) << "window " << w;
    } else if (los1[w] == 0.5) {  // half the window blocked: half the tone (the taper weighs the halves alike)
      EXPECT_NEAR(a1 / full1, 0.5, 0.05) << "window " << w;
    }
    const bool in_region = w >= 6;
    EXPECT_DOUBLE_EQ(truth.Number(r2, truth.Column("los_fraction")), in_region ? 0.0 : 1.0) << w;
    EXPECT_EQ(truth.Number(r2, truth.Column("received_ua")) == 0.0, in_region) << w;
    const double a2 = Amplitude(replay, w, 2);
    if (in_region) {
      EXPECT_LT(a2, 0.01 * full2) << "window " << w;
    } else {
      EXPECT_GT(a2, 0.9 * full2) << "window " << w;
    }
  }
}

// Bursts at either rail: replay's per-window clip count is truth's, which is
// the bursts' (4 anodes x samples) and nothing else.
TEST(SimulateFaults, ReplaysClipCountEqualsTheBurstsExactly) {
  for (const char* rail : {"high", "low"}) {
    const std::string scenario = std::string(kHead) + kEmitter1 + Emitter2("") + Pose("0, 0, 0", 7) +
                                 "[clipping]\nevery_windows = 3\nfirst_window = 1\nsamples = 25\n"
                                 "offset_samples = 1000\nrail = \"" + rail + "\"\n";
    std::string err;
    const std::string name = std::string("fault_clipping_") + rail;
    ASSERT_TRUE(SimulateAndReplay(name, scenario, &err)) << err;
    const CsvTable replay = CsvTable::Read(TempPath(name) + "/replay.csv");
    const CsvTable truth = CsvTable::Read(TempPath(name) + "/truth.csv");
    const auto rows = RowsByKey(truth);
    ASSERT_EQ(replay.num_rows(), truth.num_rows());
    for (size_t r = 0; r < replay.num_rows(); ++r) {
      const long w = replay.Integer(r, replay.Column("window")), e = replay.Integer(r, replay.Column("emitter"));
      const bool burst = w == 1 || w == 4;
      const size_t t = rows.at({w, e});
      EXPECT_EQ(replay.Integer(r, replay.Column("clipped_samples")), burst ? 100 : 0) << rail << " window " << w;
      EXPECT_EQ(truth.Integer(t, truth.Column("clipped_samples")), replay.Integer(r, replay.Column("clipped_samples")))
          << rail << " window " << w;
      EXPECT_EQ(truth.Text(t, truth.Column("fault")), burst ? "clipping" : "none");
      EXPECT_EQ(replay.Integer(r, replay.Column("flags")) & 1, burst ? 1 : 0) << rail << " window " << w;
    }
  }
}

// 50 kHz drifting at 100 kHz/s over 30 windows: truth's frequency is f + d t
// at each window's centre; a receiver at 50 kHz loses the tone, one at the
// drifted frequency finds it.
TEST(SimulateFaults, DriftMovesTheTone) {
  const std::string scenario = std::string(kHead) + kEmitter1 + "drift_hz_per_s = 100000.0\n" + Pose("0, 0, 0", 30);
  std::string err;
  ASSERT_TRUE(SimulateAndReplay("fault_drift", scenario, &err)) << err;
  const CsvTable truth = CsvTable::Read(TempPath("fault_drift") + "/truth.csv");
  for (size_t r = 0; r < truth.num_rows(); ++r) {
    const double centre_s = (truth.Integer(r, truth.Column("window")) + 0.5) * 2e-3;
    EXPECT_NEAR(truth.Number(r, truth.Column("frequency_hz")), 50000 + 1e5 * centre_s, 1e-6);
    EXPECT_EQ(truth.Text(r, truth.Column("fault")), "drift");
  }
  const CsvTable at_start = CsvTable::Read(TempPath("fault_drift") + "/replay.csv");
  // The last window's centre frequency, 55900 Hz.
  const std::string moved = TempPath("fault_drift_moved.toml");
  std::ofstream(moved) << "window_samples = 2000\nmethod = \"iq\"\n[psd]\nlength_x_mm = 9.0\nlength_y_mm = 9.0\n"
                          "[[emitter]]\nid = 1\nfrequency_hz = 55900\n";
  const std::string dir = TempPath("fault_drift");
  ASSERT_EQ(RunVlp("replay " + dir + "/capture.wav --config " + moved + " --out " + dir + "/moved.csv", &err), 0) << err;
  const CsvTable at_end = CsvTable::Read(dir + "/moved.csv");
  EXPECT_GT(Amplitude(at_start, 0, 1), 20.0 * Amplitude(at_start, 29, 1));
  EXPECT_GT(Amplitude(at_end, 29, 1), 20.0 * Amplitude(at_end, 0, 1));
  EXPECT_NEAR(Amplitude(at_end, 29, 1), Amplitude(at_start, 0, 1), 0.1 * Amplitude(at_start, 0, 1));
}

// A wall beside the emitter, high enough to be in the lens's field of view:
// the impact sits on truth's centroid of the direct and the wall's spots,
// well away from the direct spot.
TEST(SimulateFaults, TheImpactUnderAWallReflectionSitsOnTheTruthCentroid) {
  std::string head = kHead;
  head.replace(head.find("rms_ua = 0.01"), 13, "rms_ua = 0.001");  // impact noise well below the 5 um asked
  const std::string scenario = head +
                               "[[emitter]]\nid = 1\nposition_mm = [300.0, 0.0, 3000.0]\nfrequency_hz = 50000\n" +
                               Pose("0, 0, 0", 2) + Pose("100, -150, 0", 2) +
                               "[wall]\ncorner_mm = [600, -1000, 1000]\nedge_u_mm = [0, 2000, 0]\n"
                               "edge_v_mm = [0, 0, 2000]\nreflectance = 0.5\n";
  std::string err;
  ASSERT_TRUE(SimulateAndReplay("fault_wall", scenario, &err)) << err;
  const CsvTable replay = CsvTable::Read(TempPath("fault_wall") + "/replay.csv");
  const CsvTable truth = CsvTable::Read(TempPath("fault_wall") + "/truth.csv");
  const auto rows = RowsByKey(truth);
  for (size_t r = 0; r < replay.num_rows(); ++r) {
    const long w = replay.Integer(r, replay.Column("window"));
    const size_t t = rows.at({w, 1});
    const double x = replay.Number(r, replay.Column("x_mm")), y = replay.Number(r, replay.Column("y_mm"));
    const double cx = truth.Number(t, truth.Column("centroid_x_mm")), cy = truth.Number(t, truth.Column("centroid_y_mm"));
    const double tx = truth.Number(t, truth.Column("true_x_mm")), ty = truth.Number(t, truth.Column("true_y_mm"));
    EXPECT_GT(truth.Number(t, truth.Column("reflected_fraction")), 0.02) << w;
    EXPECT_EQ(truth.Text(t, truth.Column("fault")), "reflection");
    EXPECT_GT(std::hypot(cx - tx, cy - ty), 0.05) << "window " << w << ": the reflection hardly moves the spot";
    EXPECT_LT(std::hypot(x - cx, y - cy), 0.005) << "window " << w << ": impact " << x << "," << y << " centroid " << cx
                                                 << "," << cy << " direct " << tx << "," << ty;
  }
}

// The true calibration of a clean scenario locates every window within a
// few mm of the truth.
TEST(SimulateFaults, TheTrueCalibrationLocates) {
  const std::string scenario = std::string(kHead) + kEmitter1 + Emitter2("") +
                               "[[emitter]]\nid = 3\nposition_mm = [500.0, -500.0, 3000.0]\nfrequency_hz = 90000\n" +
                               Pose("0, 0, 0", 2) + Pose("200, -100, 0", 2);
  std::string err;
  ASSERT_TRUE(SimulateAndReplay("fault_clean", scenario, &err)) << err;
  const std::string dir = TempPath("fault_clean");
  ASSERT_EQ(RunVlp("locate " + dir + "/replay.csv --calib " + dir + "/calib.toml --level --out " + dir + "/fixes.csv",
                   &err),
            0)
      << err;
  const CsvTable fixes = CsvTable::Read(dir + "/fixes.csv");
  ASSERT_EQ(fixes.num_rows(), 4u);
  for (size_t r = 0; r < 4; ++r) {
    const double x = r < 2 ? 0.0 : 200.0, y = r < 2 ? 0.0 : -100.0;
    EXPECT_LT(std::hypot(fixes.Number(r, fixes.Column("x_mm")) - x, fixes.Number(r, fixes.Column("y_mm")) - y), 10.0);
  }
}

// Bad fault values: exit 2 and one line "FILE:LINE: [table] key: problem".
TEST(SimulateFaults, BadValuesAreOneLineErrorsNamingTheLine) {
  const std::string base = std::string(kHead) + kEmitter1;  // kHead's first line is empty: emitter 1 ends at line 16
  const struct {
    std::string text;
    int line;
    std::string where;
  } cases[] = {
      {base + "dark = 1\n" + Pose("0, 0, 0", 1), 17, "[emitter #1] dark: must be true or false"},
      {base + "drift_hz_per_s = -30000000.0\n" + Pose("0, 0, 0", 1), 17,
       "[emitter #1] drift_hz_per_s: takes the frequency to"},
      {base + Pose("0, 0, 0", 1) + "[wall]\ncorner_mm = [0, 0, 0]\nedge_u_mm = [1, 0, 0]\nedge_v_mm = [0, 0, 1]\n"
                                   "reflectance = 1.5\n",
       24, "[wall] reflectance: 1.5 must be"},
      {base + Pose("0, 0, 0", 1) + "[wall]\ncorner_mm = [0, 0, 0]\nedge_u_mm = [1, 0, 0]\nedge_v_mm = [2, 0, 0]\n", 23,
       "[wall] edge_v_mm: parallel to edge_u_mm"},
      {base + Pose("0, 0, 0", 1) + "[[occlusion]]\nemitter = 9\nfrom_s = 0\nto_s = 1\n", 21,
       "[occlusion #1] emitter: no [[emitter]] has id 9"},
      {base + Pose("0, 0, 0", 1) + "[[occlusion]]\nemitter = 1\nfrom_s = 0.5\nto_s = 0.5\n", 23,
       "[occlusion #1] to_s: must be > from_s"},
      {base + Pose("0, 0, 0", 1) + "[[occlusion]]\nemitter = 1\nfrom_s = 0\nto_s = 1\nregion_x_mm = [0, 1]\n", 20,
       "[occlusion #1] give either from_s and to_s, or region_x_mm and region_y_mm"},
      {base + Pose("0, 0, 0", 1) + "[[occlusion]]\nemitter = 1\nregion_x_mm = [1, 0]\nregion_y_mm = [0, 1]\n", 22,
       "[occlusion #1] region_x_mm: must be [min, max]"},
      {base + Pose("0, 0, 0", 1) + "[clipping]\nevery_windows = 2\nsamples = 2001\n", 22,
       "[clipping] samples: 2001 must be"},
      {base + Pose("0, 0, 0", 1) + "[clipping]\nevery_windows = 0\nsamples = 10\n", 21,
       "[clipping] every_windows: 0 must be"},
      {base + Pose("0, 0, 0", 1) + "[clipping]\nevery_windows = 2\nsamples = 10\noffset_samples = 1995\n", 23,
       "[clipping] offset_samples: 1995 must be"},
      {base + Pose("0, 0, 0", 1) + "[clipping]\nevery_windows = 2\nsamples = 10\nrail = \"top\"\n", 23,
       "[clipping] rail: 'top' is not one of high, low"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string path = TempPath("fault_bad_" + std::to_string(i++) + ".toml");
    std::ofstream(path) << c.text;
    std::string err;
    EXPECT_EQ(RunVlp("simulate " + path + " --out-dir " + path + ".out", &err), 2) << c.where;
    const std::string want = "vlp: error: " + path + ":" + std::to_string(c.line) + ": " + c.where;
    EXPECT_EQ(err.rfind(want, 0), 0u) << "want " << want << "\ngot " << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  }
}

}  // namespace
