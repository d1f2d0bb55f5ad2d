#include "vlp/live/uart_file_source.h"

#include "vlp/common/error.h"
#include "vlp/common/input_file.h"

namespace vlp::live {

UartFileSource::UartFileSource(const std::string& path)
    : path_(path), in_(OpenInputFile(path, std::ios::binary)) {}

SourceEvent UartFileSource::Next(std::chrono::milliseconds, SourceData& data) {
  in_.read(buffer_, sizeof(buffer_));
  const std::streamsize n = in_.gcount();
  if (in_.bad()) throw Error(path_, "read error");
  if (n <= 0) return SourceEvent::kEnd;
  data.bytes = reinterpret_cast<const uint8_t*>(buffer_);
  data.size = static_cast<size_t>(n);
  return SourceEvent::kBytes;
}

}  // namespace vlp::live
