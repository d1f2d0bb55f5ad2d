// Counter-based N(0,1) generator: sample k of stream s under seed is a pure
// function of (seed, s, k), so results do not depend on thread count or on the
// order in which windows are simulated. A 64-bit mixing hash gives two uniforms
// per pair of samples; Box-Muller turns them into two independent normals.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vlp::sim {

class CounterGaussian {
 public:
  CounterGaussian(uint64_t seed, uint64_t stream);
  double operator()(uint64_t index) const;
  // out[i] = value at first_index + i.
  void Fill(uint64_t first_index, double* out, size_t count) const;

 private:
  uint64_t key_;
};

// Stateless 64-bit finaliser (splitmix64), also used to derive stream ids.
uint64_t Mix64(uint64_t x);

}  // namespace vlp::sim
