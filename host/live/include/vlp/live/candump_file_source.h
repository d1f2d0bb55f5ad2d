// A recorded candump log (what `vlp decode --candump` reads) as a
// FrameSource, to replay and test the live pipeline offline. Never times out.
#pragma once

#include <fstream>
#include <string>

#include "vlp/live/frame_source.h"

namespace vlp::live {

class CandumpFileSource : public FrameSource {
 public:
  explicit CandumpFileSource(const std::string& path);  // throws vlp::Error(path, "cannot open")
  const std::string& name() const override { return path_; }
  SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) override;

 private:
  std::string path_;
  std::ifstream in_;
  size_t line_number_ = 0;
};

}  // namespace vlp::live
