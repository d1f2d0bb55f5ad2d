#include "vlp/live/candump_file_source.h"

#include "vlp/common/error.h"
#include "vlp/common/input_file.h"
#include "vlp/decode/candump.h"

namespace vlp::live {

CandumpFileSource::CandumpFileSource(const std::string& path) : path_(path), in_(OpenInputFile(path)) {
  SkipUtf8Bom(in_);
}

SourceEvent CandumpFileSource::Next(std::chrono::milliseconds, SourceData& data) {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_number_;
    const decode::CandumpLine kind = decode::ParseCandumpLine(line, data.frame, &data.arrival_ns);
    if (kind == decode::CandumpLine::kSkip) continue;
    data.where = "line " + std::to_string(line_number_);
    return kind == decode::CandumpLine::kFrame ? SourceEvent::kCanFrame : SourceEvent::kMalformed;
  }
  if (in_.bad()) throw Error(path_, "read error");
  return SourceEvent::kEnd;
}

}  // namespace vlp::live
