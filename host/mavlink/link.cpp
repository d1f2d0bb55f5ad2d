#include "vlp/mavlink/link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp::mavlink {
namespace {

std::string Errno(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

sockaddr_in Resolve(const LinkUrl& url) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(url.host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr)
    throw Error("--mavlink", "\"" + url.text + "\": cannot resolve host \"" + url.host + "\" (" + gai_strerror(rc) + ")");
  sockaddr_in address;
  std::memcpy(&address, found->ai_addr, sizeof(address));
  freeaddrinfo(found);
  address.sin_port = htons(url.port);
  return address;
}

class UdpLink : public Link {
 public:
  explicit UdpLink(const LinkUrl& url) : listen_(url.kind == LinkUrl::Kind::kUdp) {
    const sockaddr_in address = Resolve(url);
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd_ < 0) throw Error("--mavlink", "\"" + url.text + "\": " + Errno("socket"));
    if (listen_) {
      if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
        const std::string why = Errno("bind");
        close(fd_);
        throw Error("--mavlink", "\"" + url.text + "\": " + why);
      }
    } else {
      peer_ = address;
      have_peer_ = true;
    }
  }
  ~UdpLink() override { close(fd_); }

  int fd() const override { return fd_; }
  bool waiting_for_peer() const override { return !have_peer_; }

  bool Send(const uint8_t* data, size_t size, int, std::string* why) override {
    if (!have_peer_) {
      *why = "no peer yet";
      return false;
    }
    const ssize_t n = sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&peer_),
                             sizeof(peer_));
    if (n == static_cast<ssize_t>(size)) return true;
    *why = n < 0 ? Errno("sendto") : "sendto: short datagram";
    return false;
  }

  size_t Receive(uint8_t* buffer, size_t capacity) override {
    sockaddr_in from{};
    socklen_t length = sizeof(from);
    const ssize_t n = recvfrom(fd_, buffer, capacity, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &length);
    if (n <= 0) return 0;  // EAGAIN, or an ICMP error reported on the socket
    if (listen_) {  // mavproxy's udp: answer whoever sent last
      peer_ = from;
      have_peer_ = true;
    }
    return static_cast<size_t>(n);
  }

 private:
  bool listen_;
  int fd_ = -1;
  sockaddr_in peer_{};
  bool have_peer_ = false;
};

class SerialLink : public Link {
 public:
  explicit SerialLink(const LinkUrl& url) {
    const std::string at = "\"" + url.text + "\": ";
    fd_ = open(url.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) {
      if (errno == ENOENT) throw Error("--mavlink", at + "no such serial device");
      if (errno == EACCES) throw Error("--mavlink", at + "permission denied (add yourself to the dialout group)");
      throw Error("--mavlink", at + Errno("open"));
    }
    termios tio{};
    std::string why;
    if (tcgetattr(fd_, &tio) != 0) {
      why = errno == ENOTTY ? "not a serial port" : Errno("tcgetattr");
    } else {
      // Raw 8N1, no flow control. glibc's cfsetspeed takes the rate itself.
      cfmakeraw(&tio);
      tio.c_cflag |= CLOCAL | CREAD;
      tio.c_cflag &= ~(CSTOPB | CRTSCTS);
      tio.c_cc[VMIN] = 0;
      tio.c_cc[VTIME] = 0;
      if (cfsetspeed(&tio, static_cast<speed_t>(url.baud)) != 0) why = "unsupported baud rate " + std::to_string(url.baud);
      else if (tcsetattr(fd_, TCSANOW, &tio) != 0) why = Errno("tcsetattr");
    }
    if (!why.empty()) {
      close(fd_);
      throw Error("--mavlink", at + why);
    }
  }
  ~SerialLink() override { close(fd_); }

  int fd() const override { return fd_; }

  bool Send(const uint8_t* data, size_t size, int timeout_ms, std::string* why) override {
    size_t done = 0;
    while (done < size) {
      const ssize_t n = write(fd_, data + done, size - done);
      if (n > 0) {
        done += static_cast<size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != EAGAIN) {
        *why = Errno("write");
        return false;
      }
      pollfd p{fd_, POLLOUT, 0};
      if (poll(&p, 1, timeout_ms) <= 0) {
        *why = done > 0 ? "link too slow (message cut short)" : "link too slow";
        return false;
      }
    }
    return true;
  }

  size_t Receive(uint8_t* buffer, size_t capacity) override {
    const ssize_t n = read(fd_, buffer, capacity);
    return n > 0 ? static_cast<size_t>(n) : 0;
  }

 private:
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<Link> OpenLink(const LinkUrl& url) {
  if (url.kind == LinkUrl::Kind::kSerial) return std::make_unique<SerialLink>(url);
  return std::make_unique<UdpLink>(url);
}

}  // namespace vlp::mavlink
