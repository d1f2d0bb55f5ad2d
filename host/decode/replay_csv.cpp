#include "vlp/decode/replay_csv.h"

#include <cinttypes>
#include <cstdio>

#include "vlp/common/error.h"

namespace vlp::decode {

std::string FormatReplayRow(const ReplayRow& r) {
  char line[256];
  const double t_s = static_cast<double>(r.first_sample) / r.sample_rate_hz;
  std::snprintf(line, sizeof(line), "%" PRIu32 ",%.9f,%u,%.6f,%.6f,%.6f,%.8f,%.2f,%u", r.window, t_s,
                static_cast<unsigned>(r.emitter), r.frequency_mhz / 1000.0, r.x_nm * 1e-6,
                r.y_nm * 1e-6, r.amplitude_q8 / 256.0, r.snr_cb / 100.0,
                static_cast<unsigned>(r.flags));
  return line;
}

std::vector<ReplayRow> WindowRows(const protocol::StreamConfig& config,
                                  const protocol::WindowReport& report, const std::string& source) {
  std::vector<ReplayRow> rows;
  for (size_t k = 0; k < report.num_emitters; ++k) {
    const protocol::EmitterReport& e = report.emitter[k];
    const protocol::EmitterChannel* channel = nullptr;
    for (size_t j = 0; j < config.num_emitters; ++j)
      if (config.emitter[j].id == e.id) channel = &config.emitter[j];
    if (channel == nullptr)
      throw Error(source, "window " + std::to_string(report.window_index) + " reports emitter " +
                              std::to_string(e.id) + " that the stream config does not list");
    ReplayRow row;
    row.window = report.window_index;
    row.first_sample = uint64_t{report.window_index} * config.window_samples;
    row.sample_rate_hz = config.sample_rate_hz;
    row.emitter = e.id;
    row.frequency_mhz = channel->frequency_mhz;
    row.x_nm = e.x_nm;
    row.y_nm = e.y_nm;
    row.amplitude_q8 = e.amplitude_q8;
    row.snr_cb = e.snr_cb;
    row.flags = e.flags;
    rows.push_back(row);
  }
  return rows;
}

std::string FormatWindowRows(const protocol::StreamConfig& config,
                             const protocol::WindowReport& report, const std::string& source) {
  std::string out;
  for (const ReplayRow& row : WindowRows(config, report, source)) {
    out += FormatReplayRow(row);
    out += '\n';
  }
  return out;
}

}  // namespace vlp::decode
