// Live UART bytes from a serial port (e.g. the ST-LINK VCP /dev/ttyACM0 at
// 921600 baud), termios raw mode 8N1.
#pragma once

#include <string>

#include "vlp/live/frame_source.h"

namespace vlp::live {

class SerialSource : public FrameSource {
 public:
  // Throws vlp::Error(device, ...) for a missing device, no permission, a
  // file that is not a terminal, or an unsupported baud rate.
  SerialSource(const std::string& device, int baud);
  ~SerialSource() override;
  SerialSource(const SerialSource&) = delete;
  SerialSource& operator=(const SerialSource&) = delete;

  const std::string& name() const override { return device_; }
  bool joins_mid_stream() const override { return true; }
  SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) override;

 private:
  std::string device_;
  int fd_ = -1;
  uint8_t buffer_[4096];
};

}  // namespace vlp::live
