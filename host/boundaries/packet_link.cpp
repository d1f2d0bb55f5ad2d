#include "vlp/boundaries/packet_link.h"

#include <cmath>

namespace vlp::boundaries {

double QFunction(double v) { return 0.5 * std::erfc(v / std::sqrt(2.0)); }

double InverseQFunction(double p) {
  if (!(p > 0.0) || !(p < 1.0)) return NAN;
  // Q falls monotonically from 1 to 0; Q(-40) = 1 and Q(40) = 0 in double.
  double lo = -40.0, hi = 40.0;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (QFunction(mid) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double OokBitErrorRate(double snr) { return QFunction(std::sqrt(snr > 0.0 ? snr : 0.0)); }

double PacketDeliveryRatio(double bit_error_rate, int packet_bits) {
  return std::pow(1.0 - bit_error_rate, packet_bits);
}

double RequiredBitErrorRate(double pdr, int packet_bits) { return 1.0 - std::pow(pdr, 1.0 / packet_bits); }

double RequiredSnr(double pdr, int packet_bits) {
  const double v = InverseQFunction(RequiredBitErrorRate(pdr, packet_bits));
  return v > 0.0 ? v * v : 0.0;  // a BER of 1/2 or more needs no signal at all
}

double QFactor(double on_minus_off, double sigma_on, double sigma_off) {
  return on_minus_off / (sigma_on + sigma_off);
}

double NoiseVarianceFromQFactor(double q_factor, double responsivity, double received_power) {
  const double signal = responsivity * received_power;
  return signal * signal / (q_factor * q_factor);
}

}  // namespace vlp::boundaries
