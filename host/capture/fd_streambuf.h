// An input streambuf over a file descriptor that cannot seek (stdin, a
// pipe, a FIFO): the capture readers stream from it in blocks, so memory
// stays flat however long the capture is (private header).
#pragma once

#include <cstddef>
#include <istream>
#include <streambuf>
#include <vector>

namespace vlp::capture::detail {

class FdStreamBuf : public std::streambuf {
 public:
  // owns: close(fd) on destruction.
  FdStreamBuf(int fd, bool owns);
  ~FdStreamBuf() override;
  FdStreamBuf(const FdStreamBuf&) = delete;
  FdStreamBuf& operator=(const FdStreamBuf&) = delete;

  // Buffers at least n bytes without consuming them (fewer at end of
  // input); returns how many are buffered. For sniffing a pipe's format.
  size_t Peek(size_t n);
  // The buffered bytes Peek() counted.
  const char* peeked() const { return gptr(); }

 protected:
  int_type underflow() override;
  // Seeking fails (the readers then take the stream as one of unknown length).
  pos_type seekoff(off_type, std::ios_base::seekdir, std::ios_base::openmode) override { return pos_type(-1); }
  pos_type seekpos(pos_type, std::ios_base::openmode) override { return pos_type(-1); }

 private:
  // Appends up to the buffer's free space from fd; false at end of input.
  bool ReadMore();

  int fd_;
  bool owns_;
  std::vector<char> buffer_;
};

// An istream that owns its FdStreamBuf.
class FdInputStream : public std::istream {
 public:
  FdInputStream(int fd, bool owns) : std::istream(nullptr), buf_(fd, owns) { rdbuf(&buf_); }
  FdStreamBuf& buf() { return buf_; }

 private:
  FdStreamBuf buf_;
};

}  // namespace vlp::capture::detail
