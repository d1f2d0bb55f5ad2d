// An istream over bytes that refuses to seek, as a pipe does: the capture
// readers' unknown-length path without a real pipe (their fuzzers and tests).
#pragma once

#include <istream>
#include <streambuf>
#include <string>

namespace vlp::fuzz {

class NonSeekableStream : public std::istream {
 public:
  explicit NonSeekableStream(std::string bytes) : std::istream(nullptr), buf_(std::move(bytes)) { rdbuf(&buf_); }

 private:
  struct Buf : std::streambuf {
    explicit Buf(std::string b) : bytes(std::move(b)) { setg(bytes.data(), bytes.data(), bytes.data() + bytes.size()); }
    pos_type seekoff(off_type, std::ios_base::seekdir, std::ios_base::openmode) override { return pos_type(-1); }
    pos_type seekpos(pos_type, std::ios_base::openmode) override { return pos_type(-1); }
    std::string bytes;
  } buf_;
};

}  // namespace vlp::fuzz
