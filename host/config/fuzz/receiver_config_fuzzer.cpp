// libFuzzer target: any text is a receiver.toml that parses and builds into
// the core's configuration, or a vlp::Error; never a crash or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vlp/common/error.h"
#include "vlp/config/receiver_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const vlp::config::ReceiverFile file =
        vlp::config::ParseReceiverConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    vlp::config::BuildReceiverConfig(file, file.sample_rate_hz.value_or(1e6));
  } catch (const vlp::Error&) {
  }
  return 0;
}
