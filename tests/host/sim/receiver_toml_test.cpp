// What simulate writes to receiver.toml: the one schema's writer, read back by
// replay's reader for every scenario in scenarios/ and every scenario fuzz
// seed simulate accepts; and simulate refuses what the schema refuses,
// naming the scenario file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "support/temp_path.h"
#include "vlp/common/error.h"
#include "vlp/config/receiver_config.h"
#include "vlp/sim/scenario.h"
#include "vlp/sim/simulator.h"

namespace vlp::sim {
namespace {

// simulate's receiver.toml of `path`, read by replay's reader at the capture's rate.
void ReplayReads(const std::string& path) {
  const Scenario s = LoadScenario(path);
  std::ostringstream toml;
  WriteReceiverToml(toml, s);
  const config::ReceiverFile f = config::ParseReceiverConfig(toml.str(), path + ":receiver.toml");
  EXPECT_NO_THROW(config::BuildReceiverConfig(f, s.sample_rate_hz)) << toml.str();
}

TEST(SimulateReceiverToml, EveryScenarioAndAcceptedFuzzSeedGivesAFileReplayReads) {
  size_t scenarios = 0, nested = 0, seeds = 0;
  // Recursive: scenarios/faults/ and any other subfolder are scenarios too.
  for (const auto& e : std::filesystem::recursive_directory_iterator(VLP_SCENARIOS_DIR)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".toml" || name.find("-site") != std::string::npos) continue;  // site files
    ReplayReads(e.path().string());
    ++scenarios;
    if (e.path().parent_path() != VLP_SCENARIOS_DIR) ++nested;
  }
  for (const auto& e : std::filesystem::directory_iterator(VLP_SCENARIO_SEEDS_DIR)) {
    try {
      LoadScenario(e.path().string());
    } catch (const Error&) {
      continue;  // simulate refuses it: nothing written
    }
    ReplayReads(e.path().string());
    ++seeds;
  }
  EXPECT_GE(scenarios, 1u);
  EXPECT_GE(nested, 1u);  // scenarios/faults/ was walked
  EXPECT_GE(seeds, 1u);
}

const char* kBase = R"(sample_rate_hz = 1000000
window_samples = 1000
[[pose]]
position_mm = [0.0, 0.0, 0.0]
[[emitter]]
id = 1
position_mm = [0.0, 0.0, 3000.0]
frequency_hz = 50000
)";

std::string ErrorOf(const std::string& name, const std::string& text) {
  const std::string path = test_support::WriteTempFile(name, text);
  try {
    LoadScenario(path);
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path, 0), 0u) << what;  // the scenario file named first
    return what.substr(path.size());
  }
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

TEST(SimulateReceiverToml, SimulateRefusesWhatTheSchemaRefuses) {
  EXPECT_EQ(ErrorOf("ok.toml", kBase), "");
  EXPECT_EQ(ErrorOf("bogus.toml", "method = \"bogus\"\n" + std::string(kBase)),
            ": method 'bogus' is not one of iq, goertzel, fft, bpf, cdma");
  EXPECT_EQ(ErrorOf("window3.toml", Replace(kBase, "window_samples = 1000", "window_samples = 3")),
            ": window_samples = 3 is outside 10..1048576");
  EXPECT_EQ(ErrorOf("nyquist.toml", Replace(kBase, "50000", "600000")),
            ": emitter 1: 600000 Hz is at or above fs/2 = 500000 Hz");
  EXPECT_EQ(ErrorOf("rate.toml", Replace(kBase, "1000000", "1000000.5")),
            ": sample_rate_hz = 1000000.500000 is not a whole number of Hz (the WAV header and receiver.toml hold "
            "whole Hz)");
  EXPECT_EQ(ErrorOf("close.toml", std::string(kBase) + "[[emitter]]\nid = 2\nposition_mm = [0.0, 0.0, 3000.0]\n"
                                                        "frequency_hz = 50100\n"),
            ": emitters 1 and 2 are 100 Hz apart, closer than 2*fs/N = 2000 Hz");
  EXPECT_EQ(ErrorOf("mhz.toml", Replace(kBase, "50000", "50000.0001")),
            ": emitter 1: frequency_hz is not a whole number of mHz in 0.001..4294967.295 (receiver.toml's unit)");
}

TEST(SimulateReceiverToml, KasamiEmittersGiveMethodCdmaWithTheirCodes) {
  const std::string kasami = Replace(kBase, "frequency_hz = 50000",
                                     "frequency_hz = 100000\nmodulation = \"kasami\"\nkasami_bits = 6\nkasami_index = 3");
  const Scenario s = LoadScenario(test_support::WriteTempFile("kasami.toml", kasami));
  std::ostringstream toml;
  WriteReceiverToml(toml, s);
  const config::ReceiverToml t = config::ParseReceiverToml(toml.str(), "receiver.toml");
  EXPECT_EQ(t.params.method, config::Method::kCdma);
  EXPECT_EQ(t.params.kasami_bits, 6);
  EXPECT_EQ(t.params.emitter[0].kasami_index, 3);
  EXPECT_EQ(ErrorOf("kasami_iq.toml", "method = \"iq\"\n" + kasami), ": kasami emitters need method = \"cdma\" (not \"iq\")");
  EXPECT_EQ(ErrorOf("kasami_index.toml", Replace(kasami, "kasami_index = 3", "kasami_index = 8")),
            ": kasami_index beyond the small set (2^(kasami_bits/2) codes)");
}

}  // namespace
}  // namespace vlp::sim
