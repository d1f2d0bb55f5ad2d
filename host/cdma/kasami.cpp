#include "vlp/cdma/kasami.h"

#include <string>

#include "vlp/common/error.h"

namespace vlp::cdma {
namespace {

// Primitive polynomials x^n + ... + 1 as tap masks (bit k set: x^k term, k < n).
unsigned PrimitiveTaps(int bits) {
  switch (bits) {
    case 4: return 0x3;                            // x^4 + x + 1
    case 6: return 0x3;                            // x^6 + x + 1
    case 8: return 0x1D;                           // x^8 + x^4 + x^3 + x^2 + 1
    case 10: return 0x9;                           // x^10 + x^3 + 1
    case 12: return (1u << 6) | (1u << 4) | 0x3;   // x^12 + x^6 + x^4 + x + 1
    default: throw vlp::Error("kasami", "unsupported number of bits " + std::to_string(bits) +
                                            " (even, 4..12)");
  }
}

}  // namespace

Chips MSequence(int bits) {
  const unsigned taps = PrimitiveTaps(bits);
  const long length = (1L << bits) - 1;
  // Galois LFSR: multiply the state by x modulo the polynomial each step.
  unsigned state = 1;
  Chips out(static_cast<size_t>(length));
  for (long i = 0; i < length; ++i) {
    out[static_cast<size_t>(i)] = (state & 1u) ? int8_t{-1} : int8_t{1};
    const bool carry = (state >> (bits - 1)) & 1u;
    state = (state << 1) & ((1u << bits) - 1);
    if (carry) state ^= taps;
  }
  return out;
}

std::vector<Chips> KasamiSmallSet(int bits) {
  if (bits % 2 != 0 || bits < 4 || bits > 12) {
    throw vlp::Error("kasami", "unsupported number of bits " + std::to_string(bits) +
                                   " (even, 4..12)");
  }
  const Chips u = MSequence(bits);
  const size_t length = u.size();
  const size_t q = (1u << (bits / 2)) + 1;
  const size_t w_period = (1u << (bits / 2)) - 1;
  Chips w(length);
  for (size_t i = 0; i < length; ++i) w[i] = u[(i * q) % length];
  std::vector<Chips> set;
  set.push_back(u);
  for (size_t k = 0; k < w_period; ++k) {
    Chips s(length);
    // XOR of bits is the product of +/-1 chips.
    for (size_t i = 0; i < length; ++i) s[i] = static_cast<int8_t>(u[i] * w[(i + k) % length]);
    set.push_back(std::move(s));
  }
  return set;
}

long PeriodicCorrelation(const Chips& a, const Chips& b, long shift) {
  const long length = static_cast<long>(a.size());
  long sum = 0;
  for (long l = 0; l < length; ++l) {
    const long j = ((l + shift) % length + length) % length;
    sum += a[static_cast<size_t>(l)] * b[static_cast<size_t>(j)];
  }
  return sum;
}

}  // namespace vlp::cdma
