#include "vlp/sim/gaussian_noise.h"

#include <cmath>

namespace vlp::sim {

uint64_t Mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

CounterGaussian::CounterGaussian(uint64_t seed, uint64_t stream)
    : key_(Mix64(Mix64(seed) ^ (stream * 0xD1B54A32D192ED03ull))) {}

namespace {
inline double Uniform(uint64_t h) {  // (0, 1)
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}
inline void Pair(uint64_t key, uint64_t pair, double* z0, double* z1) {
  const uint64_t h1 = Mix64(key + 2 * pair);
  const uint64_t h2 = Mix64(key + 2 * pair + 1);
  const double r = std::sqrt(-2.0 * std::log(Uniform(h1)));
  const double a = 2.0 * M_PI * Uniform(h2);
  *z0 = r * std::cos(a);
  *z1 = r * std::sin(a);
}
}  // namespace

double CounterGaussian::operator()(uint64_t index) const {
  double z0, z1;
  Pair(key_, index / 2, &z0, &z1);
  return (index & 1) ? z1 : z0;
}

void CounterGaussian::Fill(uint64_t first_index, double* out, size_t count) const {
  size_t i = 0;
  uint64_t index = first_index;
  if ((index & 1) && count > 0) {
    out[i++] = (*this)(index++);
  }
  for (; i + 1 < count; i += 2, index += 2) Pair(key_, index / 2, &out[i], &out[i + 1]);
  if (i < count) out[i] = (*this)(index);
}

}  // namespace vlp::sim
