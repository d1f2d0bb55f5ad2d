// Fast standard normal samples for the detection tests' 10^8 draws
// (std::normal_distribution over mt19937_64 is several times slower):
// xoshiro256** seeded by splitmix64, and Box-Muller.
#pragma once

#include <cmath>
#include <cstdint>

namespace vlp::test_support {

class Gaussian {
 public:
  explicit Gaussian(uint64_t seed) {
    for (auto& s : s_) {
      seed += 0x9E3779B97F4A7C15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      s = z ^ (z >> 31);
    }
  }
  double Next() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(Bits() >> 11) + 0.5) * 0x1p-53;
    const double u2 = static_cast<double>(Bits() >> 11) * 0x1p-53;
    const double r = std::sqrt(-2 * std::log(u1));
    spare_ = r * std::sin(2 * M_PI * u2);
    have_ = true;
    return r * std::cos(2 * M_PI * u2);
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t Bits() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  uint64_t s_[4];
  double spare_ = 0;
  bool have_ = false;
};

}  // namespace vlp::test_support
