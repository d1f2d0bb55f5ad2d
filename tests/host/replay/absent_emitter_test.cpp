// Issue 11's first reproduction through the `vlp` executable: an emitter
// configured in receiver.toml but absent from the capture (130 kHz, no
// light). simulate -> replay -> calibrate -> locate: with the default
// detection (detection_pfa = 1e-6) every one of its rows is not_detected,
// no row of the real emitters is, and the fixes are back to millimetres;
// with the test turned off (detection_pfa = 1) its rows pass as good and the
// fixes go wrong, so the check can fail.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

#include "support/temp_path.h"
#include "support/vlp_command.h"
#include "vlp/common/csv_table.h"
#include "vlp/receiver/measurement.h"

namespace vlp {
namespace {

using test_support::ReadFile;
using test_support::RunVlp;
using test_support::TempPath;
using test_support::WriteTempFile;

constexpr int kAbsentId = 5;

struct PipelineResult {
  size_t absent_rows = 0, absent_not_detected = 0;
  size_t real_rows = 0, real_not_detected = 0;
  double xy_mean_mm = -1;
  int locate_rc = -1;
  std::string locate_err;
  std::string fixes_csv;
};

// The bundled scenario at 2 windows per position; the simulator's
// receiver.toml gains emitter 5 at 130 kHz (and `extra_key` at the top; its
// method becomes `method` if given), the site file a lamp 5 at the ceiling's
// centre.
PipelineResult Pipeline(const std::string& name, const std::string& extra_key, const std::string& method = "") {
  const std::string dir = TempPath(name);
  std::string text = ReadFile(std::string(VLP_SOURCE_DIR) + "/scenarios/default.toml");
  text = std::regex_replace(text, std::regex("windows = 10"), "windows = 2");
  const std::string scenario = WriteTempFile(name + "_scenario.toml", text);
  std::string err, out;
  PipelineResult r;
  EXPECT_EQ(RunVlp("--quiet simulate " + scenario + " --out-dir " + dir, &err), 0) << err;
  std::string receiver = ReadFile(dir + "/receiver.toml");
  if (!method.empty()) {
    EXPECT_TRUE(std::regex_search(receiver, std::regex("method = \"iq\"\n"))) << receiver;
    receiver = std::regex_replace(receiver, std::regex("method = \"iq\"\n"), "method = \"" + method + "\"\n");
  }
  EXPECT_NE(receiver.find("[[emitter]]"), std::string::npos) << receiver;
  // [[emitter]] tables come last in the writer's file: one more appended, a
  // top-level key put first.
  const std::string with_absent = WriteTempFile(
      name + "_receiver.toml",
      extra_key + receiver + "[[emitter]]\nid = " + std::to_string(kAbsentId) + "\nfrequency_hz = 130000\n");
  const std::string impacts = dir + "/impacts.csv";
  EXPECT_EQ(RunVlp("--quiet replay " + dir + "/capture.wav --config " + with_absent + " --out " + impacts, &err), 0)
      << err;
  const CsvTable rows = CsvTable::Read(impacts);
  for (size_t i = 0; i < rows.num_rows(); ++i) {
    const bool absent = rows.Integer(i, rows.Column("emitter")) == kAbsentId;
    const bool not_detected = rows.Integer(i, rows.Column("flags")) & kFlagNotDetected;
    (absent ? r.absent_rows : r.real_rows)++;
    (absent ? r.absent_not_detected : r.real_not_detected) += not_detected;
  }
  // The site knows the dark lamp too (it is installed, just not lit).
  const std::string site = WriteTempFile(name + "_site.toml", ReadFile(std::string(VLP_SOURCE_DIR) + "/scenarios/default-site.toml") +
                                                                  "[[emitter]]\nid = " + std::to_string(kAbsentId) +
                                                                  "\nx_mm = 0.0\ny_mm = 0.0\nz_mm = 3000.0\ntolerance_mm = 20.0\n");
  const std::string calib = dir + "/calib.toml";
  EXPECT_EQ(RunVlp("--quiet calibrate --from-replay " + impacts + " --truth " + dir + "/truth.csv --max-positions 6 --site " +
                       site + " --out " + calib,
                   &err),
            0)
      << err;
  const std::string fixes = dir + "/fixes.csv";
  r.locate_rc = RunVlp("--quiet locate " + impacts + " --calib " + calib + " --level --out " + fixes, &err);
  r.locate_err = err;
  r.fixes_csv = ReadFile(fixes);
  if (r.locate_rc != 0) return r;
  EXPECT_EQ(RunVlp("accuracy " + fixes + " --truth " + dir + "/truth.csv --skip-positions 6 --format csv", &err, &out), 0)
      << err;
  const CsvTable accuracy = CsvTable::Read(WriteTempFile(name + "_accuracy.csv", out));
  for (size_t i = 0; i < accuracy.num_rows(); ++i)
    if (accuracy.Text(i, accuracy.Column("error")) == "xy") r.xy_mean_mm = accuracy.Number(i, accuracy.Column("mean"));
  std::printf("%s: absent emitter %zu/%zu rows not_detected, real %zu/%zu; mean xy error %.3f mm\n", name.c_str(),
              r.absent_not_detected, r.absent_rows, r.real_not_detected, r.real_rows, r.xy_mean_mm);
  return r;
}

TEST(AbsentEmitter, EveryRowIsNotDetectedAndTheFixesStayRight) {
  const PipelineResult r = Pipeline("absent_default", "");
  EXPECT_EQ(r.locate_rc, 0) << r.locate_err;
  EXPECT_EQ(r.absent_rows, 24u);
  EXPECT_EQ(r.absent_not_detected, r.absent_rows);
  EXPECT_EQ(r.real_rows, 4 * r.absent_rows);
  EXPECT_EQ(r.real_not_detected, 0u);
  EXPECT_GE(r.xy_mean_mm, 0);
  EXPECT_LT(r.xy_mean_mm, 10) << "mean xy error, mm";
}

// The host's FFT method applies the same test (a rectangular window's
// Rayleigh model, docs/fixed-point.md "Detection").
TEST(AbsentEmitter, TheFftMethodFlagsItToo) {
  const PipelineResult r = Pipeline("absent_fft", "", "fft");
  EXPECT_EQ(r.locate_rc, 0) << r.locate_err;
  EXPECT_EQ(r.absent_rows, 24u);
  EXPECT_EQ(r.absent_not_detected, r.absent_rows);
  EXPECT_EQ(r.real_not_detected, 0u);
  EXPECT_GE(r.xy_mean_mm, 0);
  EXPECT_LT(r.xy_mean_mm, 10) << "mean xy error, mm";
}

// Without detection the absent emitter's rows reach locate; its chi^2 test
// then finds no consistent fix (the noise impact is far off every model), so
// no window is located and locate fails: flagged, never a wrong position.
TEST(AbsentEmitter, WithDetectionOffTheAbsentEmitterSpoilsTheFixesAndLocateRejectsThem) {
  const PipelineResult r = Pipeline("absent_off", "detection_pfa = 1\n");
  EXPECT_EQ(r.absent_not_detected, 0u);
  if (r.locate_rc == 0) {
    EXPECT_GT(r.xy_mean_mm, 50) << "mean xy error, mm: the absent emitter's rows are used";
    return;
  }
  EXPECT_EQ(r.locate_rc, 2) << r.locate_err;
  EXPECT_NE(r.locate_err.find("no window could be located"), std::string::npos) << r.locate_err;
  EXPECT_EQ(r.fixes_csv.find(",ok,"), std::string::npos) << r.fixes_csv;
}

}  // namespace
}  // namespace vlp
