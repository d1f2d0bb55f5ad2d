#include "vlp/live/serial_source.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp::live {
namespace {

struct BaudRate {
  int baud;
  speed_t speed;
};

constexpr BaudRate kBaudRates[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
};

speed_t Speed(const std::string& device, int baud) {
  std::string list;
  for (const BaudRate& b : kBaudRates) {
    if (b.baud == baud) return b.speed;
    list += (list.empty() ? "" : " ") + std::to_string(b.baud);
  }
  throw Error(device, "unsupported baud rate " + std::to_string(baud) + " (one of " + list + ")");
}

}  // namespace

SerialSource::SerialSource(const std::string& device, int baud) : device_(device) {
  const speed_t speed = Speed(device, baud);
  fd_ = open(device.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    if (errno == ENOENT) throw Error(device, "no such serial device");
    if (errno == EACCES) throw Error(device, "permission denied (add yourself to the dialout group)");
    if (errno == EBUSY) throw Error(device, "device busy (another program has it open)");
    throw Error(device, std::string("open: ") + std::strerror(errno));
  }
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const int e = errno;
    close(fd_);
    throw Error(device, e == ENOTTY ? "not a serial port" : std::string("tcgetattr: ") + std::strerror(e));
  }
  // Raw 8N1: no line editing, no CR/LF translation, no echo, no flow control.
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string why = std::string("tcsetattr: ") + std::strerror(errno);
    close(fd_);
    throw Error(device, why);
  }
  tcflush(fd_, TCIFLUSH);  // bytes from before we listened belong to no one
}

SerialSource::~SerialSource() {
  if (fd_ >= 0) close(fd_);
}

SourceEvent SerialSource::Next(std::chrono::milliseconds timeout, SourceData& data) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready < 0 && errno == EINTR) return SourceEvent::kTimeout;
  if (ready < 0) throw Error(device_, std::string("poll: ") + std::strerror(errno));
  if (ready == 0) return SourceEvent::kTimeout;
  const ssize_t n = read(fd_, buffer_, sizeof(buffer_));
  if (n > 0) {
    timespec now{};
    clock_gettime(CLOCK_REALTIME, &now);
    data.arrival_ns = int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
    data.bytes = buffer_;
    data.size = static_cast<size_t>(n);
    return SourceEvent::kBytes;
  }
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return SourceEvent::kTimeout;
  // Readable but nothing to read, or EIO: the other end hung up (USB
  // unplugged, pseudo-terminal closed).
  if (n == 0 || errno == EIO) return SourceEvent::kEnd;
  throw Error(device_, std::string("read: ") + std::strerror(errno));
}

}  // namespace vlp::live
