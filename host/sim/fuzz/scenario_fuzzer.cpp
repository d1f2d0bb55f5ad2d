// libFuzzer target: any scenario.toml loads, and its window poses are
// sampled, or it is a vlp::Error.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "vlp/common/error.h"
#include "vlp/sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const vlp::sim::Scenario s = vlp::sim::LoadScenario(vlp::fuzz::InputFile(data, size, "scenario.toml"));
    vlp::sim::WindowPoses(s);
  } catch (const vlp::Error&) {
  }
  return 0;
}
