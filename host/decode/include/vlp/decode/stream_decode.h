// Decodes a firmware output stream (UART bytes or a candump log) into impact
// rows (vlp/rows), written as `vlp replay` writes them. Broken frames are skipped, counted by reason and reported on the
// warning stream; good frames around them are kept.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "vlp/decode/frame_tracker.h"
#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/frame.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::decode {

struct DecodeOptions {
  bool counters = false;   // add the link's columns (rows::kLinkColumns: dropped_frames)
  rows::Format format = rows::Format::kCsv;
  uint32_t can_base = protocol::kDefaultCanBase;
};

// Receives decoded frames (from either transport) and writes their rows.
class DecodedRowWriter {
 public:
  DecodedRowWriter(std::string source, std::ostream& out, std::ostream& warn, DecodeOptions options);

  void Header();
  // where: position for warnings ("byte 123", "line 45").
  void Take(const protocol::DecodedFrame& frame, const std::string& where);
  const DecodeStats& stats() const { return tracker_.stats(); }

 private:
  FrameTracker tracker_;
  rows::ImpactRowWriter writer_;
};

DecodeStats DecodeUartStream(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options = {});
DecodeStats DecodeCandumpLog(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options = {});

}  // namespace vlp::decode
