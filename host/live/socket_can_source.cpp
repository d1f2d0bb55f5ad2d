#include "vlp/live/socket_can_source.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp::live {
namespace {

std::string Why(const char* call) { return std::string(call) + ": " + std::strerror(errno); }

}  // namespace

SocketCanSource::SocketCanSource(const std::string& interface) : interface_(interface) {
  // The interface first: its absence is the common mistake, and this check
  // needs no CAN support in the kernel.
  if (interface.empty() || interface.size() >= IFNAMSIZ || if_nametoindex(interface.c_str()) == 0)
    throw Error(interface, "no such CAN interface");
  const unsigned index = if_nametoindex(interface.c_str());
  fd_ = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd_ < 0) {
    if (errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT)
      throw Error(interface, "SocketCAN is not available in this kernel (" + Why("socket(PF_CAN)") +
                                 "; modprobe can_raw)");
    if (errno == EACCES || errno == EPERM) throw Error(interface, "permission denied opening a CAN socket");
    throw Error(interface, Why("socket(PF_CAN)"));
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);
  if (ioctl(fd_, SIOCGIFHWADDR, &ifr) == 0 && ifr.ifr_hwaddr.sa_family != ARPHRD_CAN) {
    close(fd_);
    throw Error(interface, "not a CAN interface");
  }
  if (ioctl(fd_, SIOCGIFFLAGS, &ifr) == 0 && (ifr.ifr_flags & IFF_UP) == 0) {
    close(fd_);
    throw Error(interface, "interface is down (ip link set " + interface +
                               " up type can bitrate 500000 dbitrate 2000000 fd on)");
  }
  const int on = 1;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)) != 0) {
    const std::string why = Why("setsockopt(CAN_RAW_FD_FRAMES)");
    close(fd_);
    throw Error(interface, "cannot receive CAN FD frames (" + why + ")");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    const bool denied = errno == EACCES || errno == EPERM;
    const std::string why = Why("bind");
    close(fd_);
    throw Error(interface, denied ? "permission denied binding the CAN socket" : why);
  }
}

SocketCanSource::~SocketCanSource() {
  if (fd_ >= 0) close(fd_);
}

SourceEvent SocketCanSource::Next(std::chrono::milliseconds timeout, SourceData& data) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, left.count() > 0 ? static_cast<int>(left.count()) : 0);
    if (ready < 0 && errno == EINTR) return SourceEvent::kTimeout;
    if (ready < 0) throw Error(interface_, Why("poll"));
    if (ready == 0) return SourceEvent::kTimeout;
    canfd_frame raw{};
    const ssize_t n = read(fd_, &raw, sizeof(raw));
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) return SourceEvent::kTimeout;
      if (errno == ENETDOWN) throw Error(interface_, "interface went down");
      throw Error(interface_, Why("read"));
    }
    ++frames_;
    data.where = "frame " + std::to_string(frames_);
    if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) return SourceEvent::kMalformed;
    // The protocol uses 11-bit data frames only: skip remote, error and
    // extended-ID frames (an extended 0x110 is not the Window frame).
    if ((raw.can_id & (CAN_RTR_FLAG | CAN_ERR_FLAG | CAN_EFF_FLAG)) != 0) continue;
    const size_t max = n == static_cast<ssize_t>(CANFD_MTU) ? CANFD_MAX_DLEN : CAN_MAX_DLEN;
    if (raw.len > max) return SourceEvent::kMalformed;
    data.frame = protocol::CanFrame{};
    data.frame.id = raw.can_id & CAN_SFF_MASK;
    data.frame.fd = n == static_cast<ssize_t>(CANFD_MTU);
    data.frame.size = raw.len;
    std::memcpy(data.frame.data, raw.data, raw.len);
    return SourceEvent::kCanFrame;
  }
}

}  // namespace vlp::live
