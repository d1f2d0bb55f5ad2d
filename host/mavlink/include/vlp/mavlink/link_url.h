// Where `vlp live --mavlink URL` sends, in mavproxy's spelling:
//   udp:HOST:PORT      listen on HOST:PORT (bind), reply to whoever last sent to us
//   udpout:HOST:PORT   send to HOST:PORT (and read what comes back on the same socket)
//   serial:DEV:BAUD    a serial port, raw 8N1 (DEV may contain ':'; the last one separates BAUD)
#pragma once

#include <cstdint>
#include <string>

namespace vlp::mavlink {

struct LinkUrl {
  enum class Kind { kUdp, kUdpOut, kSerial } kind = Kind::kUdpOut;
  std::string host;    // udp, udpout: a name or an IPv4 address (resolved when the link opens)
  uint16_t port = 0;   // udp, udpout: 1..65535
  std::string device;  // serial
  int baud = 0;        // serial: > 0
  std::string text;    // as given
};

// Throws vlp::Error(option, "URL: problem") for anything else.
LinkUrl ParseLinkUrl(const std::string& text, const std::string& option = "--mavlink");

}  // namespace vlp::mavlink
