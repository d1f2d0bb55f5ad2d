#include "vlp/decode/stream_decode.h"

#include <iterator>
#include <vector>

#include "vlp/common/error.h"
#include "vlp/decode/candump.h"
#include "vlp/decode/replay_csv.h"
#include "vlp/protocol/uart_link.h"

namespace vlp::decode {

ReplayCsvWriter::ReplayCsvWriter(std::string source, std::ostream& out, std::ostream& warn,
                                 DecodeOptions options)
    : tracker_("vlp decode", std::move(source), warn), out_(out), options_(options) {}

void ReplayCsvWriter::Header() {
  out_ << kReplayCsvHeader;
  if (options_.counters)
    out_ << ",first_sample,clipped_samples,overruns_total,missing_samples,dropped_frames";
  out_ << '\n';
}

void ReplayCsvWriter::Take(const protocol::DecodedFrame& d, const std::string& where) {
  if (!tracker_.Take(d, where)) return;
  const protocol::StreamConfig& config = tracker_.config();
  std::string rows = FormatWindowRows(config, d.window, tracker_.source() + ": " + where);
  if (options_.counters) {
    const std::string extra = "," + std::to_string(uint64_t{d.window.window_index} * config.window_samples) +
                              "," + std::to_string(d.window.clipped_samples) + "," +
                              std::to_string(d.window.overruns_total) + "," +
                              std::to_string(d.window.missing_samples) + "," +
                              std::to_string(d.window.dropped_frames);
    std::string with;
    size_t start = 0;
    for (size_t nl = rows.find('\n'); nl != std::string::npos; nl = rows.find('\n', start)) {
      with += rows.substr(start, nl - start) + extra + '\n';
      start = nl + 1;
    }
    rows = with;
  }
  out_ << rows;
}

DecodeStats DecodeUartStream(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options) {
  ReplayCsvWriter writer(source, out, warn, options);
  writer.Header();
  protocol::UartDeframer deframer;
  size_t offset = 0;
  char buffer[4096];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    const size_t n = static_cast<size_t>(in.gcount());
    for (size_t i = 0; i < n; ++i, ++offset) {
      const uint8_t b = static_cast<uint8_t>(buffer[i]);
      deframer.Feed(&b, 1, [&](const protocol::DecodedFrame& d) {
        writer.Take(d, "frame ending at byte " + std::to_string(offset));
      });
    }
  }
  if (in.bad()) throw Error(source, "read error");
  DecodeStats stats = writer.stats();
  if (deframer.pending() > 0) {
    ++stats.rejected;
    ++stats.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)];
    warn << "vlp decode: " << source << ": " << deframer.pending()
         << " bytes after the last delimiter (truncated frame)\n";
  }
  return stats;
}

DecodeStats DecodeCandumpLog(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options) {
  ReplayCsvWriter writer(source, out, warn, options);
  writer.Header();
  protocol::CanAssembler assembler(options.can_base);
  std::string line;
  size_t number = 0;
  size_t malformed = 0;
  while (std::getline(in, line)) {
    ++number;
    protocol::CanFrame frame;
    const CandumpLine kind = ParseCandumpLine(line, frame);
    if (kind == CandumpLine::kSkip) continue;
    if (kind == CandumpLine::kMalformed) {
      ++malformed;
      warn << "vlp decode: " << source << ": line " << number << ": not a candump frame\n";
      continue;
    }
    const std::string where = "line " + std::to_string(number);
    assembler.Feed(frame, [&](const protocol::DecodedFrame& d) { writer.Take(d, where); });
  }
  assembler.Finish([&](const protocol::DecodedFrame& d) { writer.Take(d, "end of log"); });
  DecodeStats stats = writer.stats();
  stats.rejected += malformed;
  return stats;
}

}  // namespace vlp::decode
