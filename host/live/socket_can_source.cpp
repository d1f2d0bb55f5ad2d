#include "vlp/live/socket_can_source.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <linux/sock_diag.h>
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
  if (setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)) != 0) {
    const std::string why = Why("setsockopt(SO_RXQ_OVFL)");
    close(fd_);
    throw Error(interface, "cannot count lost frames (" + why + ")");
  }
  // The kernel's receive time of each frame (CLOCK_REALTIME): the fixes' arrival stamp.
  if (setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)) != 0) {
    const std::string why = Why("setsockopt(SO_TIMESTAMPNS)");
    close(fd_);
    throw Error(interface, "cannot timestamp frames (" + why + ")");
  }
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
    iovec iov{&raw, sizeof(raw)};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(uint32_t)) + CMSG_SPACE(sizeof(timespec))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof(control);
    const ssize_t n = recvmsg(fd_, &msg, 0);
    data.arrival_ns = 0;
    if (n >= 0) {
      for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
          uint32_t drops = 0;
          std::memcpy(&drops, CMSG_DATA(c), sizeof(drops));
          if (drops > drops_) drops_ = drops;
        } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
          timespec t{};
          std::memcpy(&t, CMSG_DATA(c), sizeof(t));
          data.arrival_ns = int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
        }
      }
    }
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) return SourceEvent::kTimeout;
      if (errno == ENETDOWN) throw Error(interface_, "interface went down");
      if (errno == ENODEV) throw Error(interface_, "interface was removed");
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

uint64_t SocketCanSource::lost_frames() {
  // The drops of frames that nothing has followed yet reach no cmsg: ask.
  uint32_t info[SK_MEMINFO_VARS] = {};
  socklen_t size = sizeof(info);
  if (getsockopt(fd_, SOL_SOCKET, SO_MEMINFO, info, &size) == 0 && size > SK_MEMINFO_DROPS * sizeof(uint32_t) &&
      info[SK_MEMINFO_DROPS] > drops_)
    drops_ = info[SK_MEMINFO_DROPS];
  return drops_;
}

}  // namespace vlp::live
