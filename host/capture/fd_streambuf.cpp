#include "fd_streambuf.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace vlp::capture::detail {

namespace {
constexpr size_t kBufferBytes = 1 << 16;
}

FdStreamBuf::FdStreamBuf(int fd, bool owns) : fd_(fd), owns_(owns), buffer_(kBufferBytes) {
  setg(buffer_.data(), buffer_.data(), buffer_.data());
}

FdStreamBuf::~FdStreamBuf() {
  if (owns_) ::close(fd_);
}

bool FdStreamBuf::ReadMore() {
  char* end = egptr();
  const size_t room = static_cast<size_t>(buffer_.data() + buffer_.size() - end);
  if (room == 0) return false;
  ssize_t got;
  do {
    got = ::read(fd_, end, room);
  } while (got < 0 && errno == EINTR);
  // A read error ends the input like end of file: the readers then report
  // the capture as truncated, naming the file.
  if (got <= 0) return false;
  setg(eback(), gptr(), end + got);
  return true;
}

size_t FdStreamBuf::Peek(size_t n) {
  // Move what is left to the front so n bytes fit.
  const size_t have = static_cast<size_t>(egptr() - gptr());
  std::memmove(buffer_.data(), gptr(), have);
  setg(buffer_.data(), buffer_.data(), buffer_.data() + have);
  while (static_cast<size_t>(egptr() - gptr()) < n && ReadMore()) {
  }
  return static_cast<size_t>(egptr() - gptr());
}

FdStreamBuf::int_type FdStreamBuf::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  setg(buffer_.data(), buffer_.data(), buffer_.data());
  if (!ReadMore()) return traits_type::eof();
  return traits_type::to_int_type(*gptr());
}

}  // namespace vlp::capture::detail
