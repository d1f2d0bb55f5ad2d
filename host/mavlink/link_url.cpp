#include "vlp/mavlink/link_url.h"

#include <cerrno>
#include <cstdlib>

#include "vlp/common/error.h"

namespace vlp::mavlink {
namespace {

constexpr const char* kForms = "udp:HOST:PORT, udpout:HOST:PORT or serial:DEV:BAUD";

// A whole decimal number in [lo, hi], nothing else.
bool ParseWhole(const std::string& s, long lo, long hi, long* value) {
  if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  const long v = std::strtol(s.c_str(), nullptr, 10);
  if (errno != 0 || v < lo || v > hi) return false;
  *value = v;
  return true;
}

}  // namespace

LinkUrl ParseLinkUrl(const std::string& text, const std::string& option) {
  auto fail = [&](const std::string& problem) { return Error(option, "\"" + text + "\": " + problem); };
  LinkUrl url;
  url.text = text;
  const size_t colon = text.find(':');
  const std::string scheme = colon == std::string::npos ? text : text.substr(0, colon);
  if (scheme == "udp") url.kind = LinkUrl::Kind::kUdp;
  else if (scheme == "udpout") url.kind = LinkUrl::Kind::kUdpOut;
  else if (scheme == "serial") url.kind = LinkUrl::Kind::kSerial;
  else throw fail("unknown link (one of " + std::string(kForms) + ")");
  const size_t last = text.rfind(':');
  if (colon == std::string::npos || last == colon) throw fail("expected " + scheme + (scheme == "serial" ? ":DEV:BAUD" : ":HOST:PORT"));
  const std::string first = text.substr(colon + 1, last - colon - 1), second = text.substr(last + 1);
  long value = 0;
  if (url.kind == LinkUrl::Kind::kSerial) {
    if (first.empty()) throw fail("no serial device (serial:DEV:BAUD)");
    if (!ParseWhole(second, 1, 100000000, &value)) throw fail("baud rate \"" + second + "\" is not a whole number > 0");
    url.device = first;
    url.baud = static_cast<int>(value);
    return url;
  }
  if (first.empty()) throw fail("no host (" + scheme + ":HOST:PORT)");
  if (first.find(':') != std::string::npos) throw fail("host \"" + first + "\" has a ':' (IPv6 is not supported)");
  if (!ParseWhole(second, 1, 65535, &value)) throw fail("port \"" + second + "\" is not a number 1..65535");
  url.host = first;
  url.port = static_cast<uint16_t>(value);
  return url;
}

}  // namespace vlp::mavlink
