// Little-endian field writer and reader over a fixed byte buffer (no heap).
// Both stop at the end of the buffer and remember that they did.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::protocol {

class ByteWriter {
 public:
  constexpr ByteWriter(uint8_t* data, size_t capacity) : data_(data), capacity_(capacity) {}

  constexpr void U8(uint8_t v) { Put(v, 1); }
  constexpr void U16(uint16_t v) { Put(v, 2); }
  constexpr void U32(uint32_t v) { Put(v, 4); }
  constexpr void I16(int16_t v) { Put(static_cast<uint16_t>(v), 2); }
  constexpr void I32(int32_t v) { Put(static_cast<uint32_t>(v), 4); }

  constexpr size_t size() const { return size_; }
  constexpr bool ok() const { return ok_; }

 private:
  constexpr void Put(uint32_t v, size_t bytes) {
    if (!ok_ || capacity_ - size_ < bytes) {
      ok_ = false;
      return;
    }
    for (size_t b = 0; b < bytes; ++b) data_[size_++] = static_cast<uint8_t>(v >> (8 * b));
  }

  uint8_t* data_;
  size_t capacity_;
  size_t size_ = 0;
  bool ok_ = true;
};

class ByteReader {
 public:
  constexpr ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  constexpr uint8_t U8() { return static_cast<uint8_t>(Get(1)); }
  constexpr uint16_t U16() { return static_cast<uint16_t>(Get(2)); }
  constexpr uint32_t U32() { return Get(4); }
  constexpr int16_t I16() { return static_cast<int16_t>(static_cast<uint16_t>(Get(2))); }
  constexpr int32_t I32() { return static_cast<int32_t>(Get(4)); }

  constexpr size_t remaining() const { return size_ - pos_; }
  constexpr bool ok() const { return ok_; }

 private:
  constexpr uint32_t Get(size_t bytes) {
    if (!ok_ || size_ - pos_ < bytes) {
      ok_ = false;
      return 0;
    }
    uint32_t v = 0;
    for (size_t b = 0; b < bytes; ++b) v |= uint32_t{data_[pos_++]} << (8 * b);
    return v;
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace vlp::protocol
