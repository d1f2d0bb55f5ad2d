// Kasami sequences, small set (Kasami 1968; multiple-access paper, Table 1).
// For an even number of bits n the set holds 2^(n/2) sequences of length
// 2^n - 1 whose periodic cross-correlations are bounded by 2^(n/2) + 1.
#pragma once

#include <cstdint>
#include <vector>

namespace vlp::cdma {

using Chips = std::vector<int8_t>;  // +1 / -1

// Maximal-length (m-)sequence of 2^n - 1 chips from a primitive polynomial,
// as +/-1 (bit 0 -> +1, bit 1 -> -1). n in {4, 6, 8, 10, 12}.
Chips MSequence(int bits);

// The small Kasami set for an even n in [4, 12]: element 0 is the m-sequence u,
// element k >= 1 is u XOR (w shifted by k-1), w = u decimated by 2^(n/2)+1.
// Throws vlp::Error for an unsupported n.
std::vector<Chips> KasamiSmallSet(int bits);

// Periodic correlation sum_l a[l] b[(l + shift) mod L] (paper eq. 13).
long PeriodicCorrelation(const Chips& a, const Chips& b, long shift);

}  // namespace vlp::cdma
