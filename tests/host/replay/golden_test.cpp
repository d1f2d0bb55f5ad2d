// The bundled golden capture against its double reference
// (tests/data/replay/make_golden.py, numpy): every method, every window.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "vlp/replay/replay.h"
#include "support/temp_path.h"

namespace vlp::replay {
namespace {

const std::string kDir = VLP_REPLAY_DATA_DIR;

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string ConfigWithMethod(const std::string& method) {
  std::ifstream in(kDir + "/golden_3emitters.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("method = \"iq\""), 13, "method = \"" + method + "\"");
  const std::string path = test_support::TempPath("golden_" + method + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::string Replay(const std::string& method, size_t block_frames, Format format = Format::kCsv,
                   std::string* log_text = nullptr) {
  ReplayOptions o;
  o.capture_path = kDir + "/golden_3emitters.wav";
  o.config_path = ConfigWithMethod(method);
  o.block_frames = block_frames;
  o.format = format;
  std::ostringstream out, log;
  RunReplay(o, out, log);
  if (log_text) *log_text = log.str();
  return out.str();
}

struct Tolerance {
  double position_mm;
  double amplitude_rel;
};

class Golden : public ::testing::TestWithParam<std::pair<const char*, Tolerance>> {};

// Tolerances: iq reads Q15 reference tables (rounding 2^-16 relative per
// sample, here with 3x larger ambient DC and flicker leaking through it) and
// rounds amplitudes to Q8 (0.002 LSB); goertzel uses double-precision
// coefficients, its error is the Q8 input and Q30 rounding; fft is the same
// double math as the reference, to the rows' precision (1 nm; amplitudes
// rounded to Q8, 1/512 LSB at most: 3e-6 of the smallest, 500 LSB).
TEST_P(Golden, MatchesTheDoubleReference) {
  const auto [method, tol] = GetParam();
  std::ifstream in(kDir + "/golden_3emitters.expected.csv");
  std::stringstream s;
  s << in.rdbuf();
  const auto expected = ParseCsv(s.str());
  std::string log;
  const auto got = ParseCsv(Replay(method, 65536, Format::kCsv, &log));
  ASSERT_EQ(got.size(), expected.size());  // 20 full windows x 3 emitters + header
  EXPECT_EQ(got[0][0], "window");
  EXPECT_NE(log.find("last 437 frames (a partial window of 1000) skipped"), std::string::npos) << log;
  double worst_position = 0, worst_amplitude = 0;
  for (size_t i = 1; i < got.size(); ++i) {
    for (int col : {0, 2}) ASSERT_EQ(got[i][col], expected[i][col]) << "row " << i;
    EXPECT_NEAR(std::stod(got[i][1]), std::stod(expected[i][1]), 1e-12);
    for (int col : {4, 5})
      worst_position = std::max(worst_position, std::fabs(std::stod(got[i][col]) - std::stod(expected[i][col])));
    const double a = std::stod(expected[i][6]);
    worst_amplitude = std::max(worst_amplitude, std::fabs(std::stod(got[i][6]) - a) / a);
    EXPECT_EQ(got[i][8], "0") << "flags, row " << i;
  }
  EXPECT_LT(worst_position, tol.position_mm) << method;
  EXPECT_LT(worst_amplitude, tol.amplitude_rel) << method;
  std::printf("%s: worst |dx|,|dy| = %.3g mm, worst amplitude %.3g relative\n", method, worst_position,
              worst_amplitude);
}

INSTANTIATE_TEST_SUITE_P(Methods, Golden,
                         ::testing::Values(std::make_pair("iq", Tolerance{50e-6, 3e-5}),
                                           std::make_pair("goertzel", Tolerance{5e-6, 1e-5}),
                                           std::make_pair("fft", Tolerance{1.5e-6, 4e-6})));

// bpf has its own (filtered RMS) estimate: after its start-up it agrees
// with the reference to within the filters' noise bandwidth.
TEST(Golden, BandPassAgreesAfterSettling) {
  std::ifstream in(kDir + "/golden_3emitters.expected.csv");
  std::stringstream s;
  s << in.rdbuf();
  const auto expected = ParseCsv(s.str());
  const auto got = ParseCsv(Replay("bpf", 65536));
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 1 + 3 * 3; i < got.size(); ++i) {  // windows 3..19
    for (int col : {4, 5}) EXPECT_NEAR(std::stod(got[i][col]), std::stod(expected[i][col]), 5e-3) << i;
    EXPECT_NEAR(std::stod(got[i][6]) / std::stod(expected[i][6]), 1.0, 2e-3) << i;
  }
}

TEST(Golden, OutputDoesNotDependOnTheReadBlockSize) {
  for (const char* m : {"iq", "goertzel", "fft", "bpf"}) EXPECT_EQ(Replay(m, 65536), Replay(m, 777)) << m;
}

TEST(Golden, JsonLinesCarryTheSameNumbers) {
  const std::string jsonl = Replay("iq", 4096, Format::kJsonl);
  const auto csv = ParseCsv(Replay("iq", 4096));
  std::istringstream in(jsonl);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    EXPECT_EQ(line.front(), '{');
    EXPECT_EQ(line.back(), '}');
    EXPECT_NE(line.find("\"x_mm\":" + csv[n][4] + ","), std::string::npos) << line;
  }
  EXPECT_EQ(n, csv.size() - 1);
}

}  // namespace
}  // namespace vlp::replay
