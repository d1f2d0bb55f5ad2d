#include "vlp/decode/window_rows.h"

#include "vlp/common/error.h"
#include "vlp/rows/receiver_rows.h"

namespace vlp::decode {

std::vector<rows::ImpactRow> WindowRows(const protocol::StreamConfig& config, const protocol::WindowReport& report,
                                        const std::string& source) {
  std::vector<rows::ImpactRow> out;
  for (size_t k = 0; k < report.num_emitters; ++k) {
    const uint16_t id = report.emitter[k].id;
    const protocol::EmitterChannel* channel = nullptr;
    for (size_t j = 0; j < config.num_emitters; ++j)
      if (config.emitter[j].id == id) channel = &config.emitter[j];
    if (channel == nullptr)
      throw Error(source, "window " + std::to_string(report.window_index) + " reports emitter " +
                              std::to_string(id) + " that the stream config does not list");
    out.push_back(rows::RowOfReport(config, report, k, channel->frequency_mhz));
  }
  return out;
}

}  // namespace vlp::decode
