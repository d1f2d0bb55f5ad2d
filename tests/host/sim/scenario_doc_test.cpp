// docs/scenario.md against the code: the key table against the scenario
// reader (the keys the reader asks for, over scenarios that take each branch:
// noise kinds, path kinds, sine and Kasami emitters, both kinds of occlusion,
// clipping bursts, are exactly the keys the page lists), and the truth.csv
// table against the header WriteTruthCsv writes.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/doc_key_table.h"
#include "vlp/common/toml_reader.h"
#include "vlp/sim/scenario.h"
#include "vlp/sim/simulator.h"

namespace vlp::sim {
namespace {

const char* kCommon =
    "sample_rate_hz = 1000000\nwindow_samples = 10000\nseed = 3\n"
    "[psd]\nlength_x_mm = 9.0\nlength_y_mm = 9.0\nbandwidth_hz = 200000\nresponsivity_a_per_w = 0.5\n"
    "[lens]\nfocal_length_mm = 8.0\ncx_mm = 0.0\ncy_mm = 0.0\nk1 = 0.0\nk2 = 0.0\naperture_area_mm2 = 28.0\n"
    "misalignment_deg = [0, 0, 0]\n"
    "[adc]\nbits = 12\nfull_scale_ua = 2.0\n"
    "[ambient]\ndc_ua = 0.0\nflicker_depth = 0.0\nflicker_hz = 100.0\n";

const char* kSineEmitter =
    "[[emitter]]\nid = 1\nposition_mm = [0, 0, 2900]\nfrequency_hz = 50000\nnormal = [0, 0, -1]\n"
    "half_power_angle_deg = 60.0\npower_w = 1.0\nmodulation_depth = 1.0\nmodulation = \"sine\"\n"
    "harmonics = [[2, 0.01]]\nclock_ppm = 0.0\njitter_ns = 0.0\ndelay_s = 0.0\ndark = false\ndrift_hz_per_s = 10.0\n";

const char* kKasamiEmitter =
    "[[emitter]]\nid = 2\nposition_mm = [0, 0, 2900]\nfrequency_hz = 100000\nmodulation = \"kasami\"\n"
    "kasami_bits = 10\nkasami_index = 1\n";

const char* kOcclusionTime = "[[occlusion]]\nemitter = 1\nfrom_s = 0.001\nto_s = 0.002\n";
const char* kOcclusionRegion = "[[occlusion]]\nemitter = 1\nregion_x_mm = [-100, 100]\nregion_y_mm = [-100, 100]\n";
const char* kClipping =
    "[clipping]\nevery_windows = 10\nfirst_window = 0\nsamples = 50\noffset_samples = 0\nrail = \"high\"\n";

const char* kPose = "[[pose]]\nposition_mm = [0, 0, 100]\nyaw_deg = 0.0\nroll_deg = 0.0\npitch_deg = 0.0\nwindows = 1\n";
const char* kLine =
    "[path]\nkind = \"line\"\nspeed_mm_s = 100.0\nyaw_deg = 0.0\nroll_deg = 0.0\npitch_deg = 0.0\n"
    "from_mm = [0, 0, 100]\nto_mm = [500, 0, 100]\n";
const char* kCircle =
    "[path]\nkind = \"circle\"\nspeed_mm_s = 100.0\ncentre_mm = [0, 0, 100]\nradius_mm = 300.0\nduration_s = 2.0\n";
const char* kWall =
    "[wall]\ncorner_mm = [0, 0, 0]\nedge_u_mm = [1000, 0, 0]\nedge_v_mm = [0, 0, 1000]\nreflectance = 0.5\n"
    "patches_u = 20\npatches_v = 20\n";

TEST(ScenarioDoc, ThePageListsExactlyTheKeysTheReaderKnows) {
  const std::string variants[] = {
      std::string("method = \"iq\"\n") + kCommon + "[noise]\nsnr_dbhz = 62.0\nbandwidth_hz = 500000\n" + kWall +
          kSineEmitter + kOcclusionTime + kClipping + kPose,
      std::string(kCommon) + "[noise]\nsnr_db = 40.0\n" + kSineEmitter + kOcclusionRegion + kLine,
      std::string(kCommon) + "[noise]\nrms_ua = 0.001\n" + kKasamiEmitter + kCircle,
  };
  std::set<std::string> asked;
  for (const std::string& text : variants) {
    const TomlDocument doc = TomlDocument::Parse(text, "scenario variant");
    ReadScenario(doc);
    asked.insert(doc.KeysAskedFor().begin(), doc.KeysAskedFor().end());
  }
  const auto keys = test_support::ReadDocKeyTable(VLP_SOURCE_DIR "/docs/scenario.md");
  EXPECT_EQ(asked, test_support::DocKeyNames(keys));
}

// The columns of the page's "## truth.csv" table ("`a`, `b`" cells name two), in order.
std::vector<std::string> TruthColumnsOfThePage() {
  std::ifstream in(VLP_SOURCE_DIR "/docs/scenario.md");
  std::string line;
  bool in_section = false;
  std::vector<std::string> columns;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## truth.csv";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(2, line.find(" |", 2) - 2);
    for (size_t at = cell.find('`'); at != std::string::npos; at = cell.find('`', cell.find('`', at + 1) + 1)) {
      const size_t end = cell.find('`', at + 1);
      columns.push_back(cell.substr(at + 1, end - at - 1));
    }
  }
  return columns;
}

TEST(ScenarioDoc, TheTruthTableListsTheColumnsWriteTruthCsvWrites) {
  std::ostringstream csv;
  WriteTruthCsv(csv, {});
  std::vector<std::string> header;
  std::stringstream line(csv.str().substr(0, csv.str().find('\n')));
  for (std::string c; std::getline(line, c, ',');) header.push_back(c);
  EXPECT_EQ(TruthColumnsOfThePage(), header);
}

}  // namespace
}  // namespace vlp::sim
