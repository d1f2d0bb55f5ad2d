// Integer helpers with exactly defined results, so that the MCU and the host
// compute the same bits. All shifts of signed values are arithmetic (C++20
// semantics, implemented by GCC on both targets).
#pragma once

#include <stdint.h>

namespace vlp::fixed {

// floor(a * b / 2^30) for any a, b whose exact result fits in int64.
// Split a = hi * 2^32 + lo (lo unsigned) so that no product needs more than
// 64 bits; the identity is exact, so every target gives the same bits.
constexpr int64_t MulQ30(int64_t a, int32_t b) {
  const int64_t hi = a >> 32;                       // signed high word
  const uint64_t lo = static_cast<uint64_t>(a) & 0xFFFFFFFFu;
  const int64_t lo_product = static_cast<int64_t>(lo) * b;  // |.| < 2^63
  return hi * b * 4 + (lo_product >> 30);
}

// Same with round-half-up instead of floor.
constexpr int64_t MulQ30Round(int64_t a, int32_t b) {
  const int64_t hi = a >> 32;
  const uint64_t lo = static_cast<uint64_t>(a) & 0xFFFFFFFFu;
  const int64_t lo_product = static_cast<int64_t>(lo) * b;
  return hi * b * 4 + ((lo_product + (int64_t{1} << 29)) >> 30);
}

// Number of significant bits of v (0 for 0).
constexpr int BitLength(uint64_t v) {
  int n = 0;
  while (v != 0) {
    v >>= 1;
    ++n;
  }
  return n;
}

constexpr uint64_t Abs64(int64_t v) {
  return v < 0 ? uint64_t{0} - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
}

// floor(sqrt(v)), exactly. A single-precision estimate (IEEE sqrt: the
// Cortex-M4F's VSQRT, SSE on the host) is within ~300 of the root, one
// Newton step in single precision brings it within a few units, and exact
// integer steps finish: the result is the floor on every target whatever
// the estimate, at ~80 instructions on the MCU instead of ~370 bit by bit.
inline uint32_t Isqrt64(uint64_t v) {
  if (v == 0) return 0;
  const float root = __builtin_sqrtf(static_cast<float>(v));
  uint64_t r = root >= 4294967295.0f ? 0xFFFFFFFFu : static_cast<uint64_t>(root);
  if (r == 0) r = 1;
  // v - r^2 is below 2^42 in magnitude here: exact in int64 (two's complement).
  const int64_t diff = static_cast<int64_t>(v - r * r);
  const int64_t step = static_cast<int64_t>(static_cast<float>(diff) / (2.0f * static_cast<float>(r)));
  const int64_t moved = static_cast<int64_t>(r) + step;
  r = moved < 1 ? 1 : (moved > 0xFFFFFFFF ? 0xFFFFFFFFu : static_cast<uint64_t>(moved));
  while (r * r > v) --r;
  while (r < 0xFFFFFFFFu && (r + 1) * (r + 1) <= v) ++r;
  return static_cast<uint32_t>(r);
}

// round(n / d) for d > 0, halves away from zero.
constexpr int64_t RoundDiv(int64_t n, int64_t d) {
  return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

// Shift that brings max(|values|) below 2^bits (0 if already below).
constexpr int NormalizingShift(uint64_t max_abs, int bits) {
  const int length = BitLength(max_abs);
  return length > bits ? length - bits : 0;
}

}  // namespace vlp::fixed
