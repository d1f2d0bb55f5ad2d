// libFuzzer target: the calibration's files (calib.toml, site.toml and the
// observations CSV; the first byte picks which) parse or give a vlp::Error.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/calib/observations_file.h"
#include "vlp/calib/site_file.h"
#include "vlp/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  try {
    switch (data[0] % 3) {
      case 0: vlp::calib::ReadCalibration(vlp::fuzz::InputFile(data + 1, size - 1, "calib.toml")); break;
      case 1: vlp::calib::ReadSite(vlp::fuzz::InputFile(data + 1, size - 1, "site.toml")); break;
      default: vlp::calib::ReadObservations(vlp::fuzz::InputFile(data + 1, size - 1, "observations.csv")); break;
    }
  } catch (const vlp::Error&) {
  }
  return 0;
}
