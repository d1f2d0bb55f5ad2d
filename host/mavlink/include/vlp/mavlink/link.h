// The byte transport under the MAVLink sink: a UDP socket (udp: bound, replies
// to the last sender; udpout: sends to the given address) or a serial port.
// Used from the sink's own thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "vlp/mavlink/link_url.h"

namespace vlp::mavlink {

class Link {
 public:
  virtual ~Link() = default;
  virtual int fd() const = 0;  // poll() it for POLLIN, then Receive()
  // One whole message. False, with the reason, if it was not sent: a send
  // error, the link too slow (serial, after timeout_ms), or (udp) no peer yet.
  virtual bool Send(const uint8_t* data, size_t size, int timeout_ms, std::string* why) = 0;
  // What is there to read (0: nothing, or a datagram from no one we know).
  virtual size_t Receive(uint8_t* buffer, size_t capacity) = 0;
  // udp: no one has sent to us yet, so there is no one to send to.
  virtual bool waiting_for_peer() const { return false; }
};

// Opens (binds, resolves) the link. Throws vlp::Error("--mavlink", "URL: problem").
std::unique_ptr<Link> OpenLink(const LinkUrl& url);

}  // namespace vlp::mavlink
