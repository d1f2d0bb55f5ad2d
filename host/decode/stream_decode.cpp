#include "vlp/decode/stream_decode.h"

#include <iterator>
#include <vector>

#include "vlp/common/error.h"
#include "vlp/decode/candump.h"
#include "vlp/decode/window_rows.h"
#include "vlp/protocol/uart_link.h"

namespace vlp::decode {

DecodedRowWriter::DecodedRowWriter(std::string source, std::ostream& out, std::ostream& warn,
                                   DecodeOptions options)
    : tracker_("vlp decode", std::move(source), warn),
      writer_(out, options.format, rows::kImpactColumns | (options.counters ? rows::kLinkColumns : 0u)) {}

void DecodedRowWriter::Header() { writer_.Header(); }

void DecodedRowWriter::Take(const protocol::DecodedFrame& d, const std::string& where) {
  if (!tracker_.Take(d, where)) return;
  for (const rows::ImpactRow& row : WindowRows(tracker_.config(), d.window, tracker_.source() + ": " + where))
    writer_.Write(row);
}

DecodeStats DecodeUartStream(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options) {
  DecodedRowWriter writer(source, out, warn, options);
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
  DecodedRowWriter writer(source, out, warn, options);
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
