// The optical-boundaries paper's link statistics (Popoola et al. 2019,
// eqs. 4-12): an OOK link's bit error rate from its SNR, a packet's delivery
// ratio from the bit error rate, and the receiver noise measured through
// the Q-factor of an OOK pulse train. Pure functions of doubles.
#pragma once

namespace vlp::boundaries {

// Q(v) = P(N(0,1) > v) = erfc(v / sqrt 2) / 2 (eq. 8).
double QFunction(double v);
// v with Q(v) = p, for 0 < p < 1 (bisection to 1e-12 in v).
double InverseQFunction(double p);

// OOK: BER = Q(sqrt(SNR)) (eq. 9), SNR = (R Pr)^2 / sigma_t^2 (eq. 4), linear.
double OokBitErrorRate(double snr);

// PDR = (1 - BER)^Np: every bit of the packet must arrive (eq. 11).
double PacketDeliveryRatio(double bit_error_rate, int packet_bits);
// The BER that gives a delivery ratio pdr: 1 - pdr^(1/Np) (eq. 12).
double RequiredBitErrorRate(double pdr, int packet_bits);
// The linear SNR an OOK receiver needs for that delivery ratio:
// Q^-1(1 - pdr^(1/Np))^2 (eqs. 9 and 12).
double RequiredSnr(double pdr, int packet_bits);

// Q = (v_on - v_off) / (sigma_on + sigma_off) of a measured OOK pulse (eq. 6).
double QFactor(double on_minus_off, double sigma_on, double sigma_off);
// sigma_t^2 = (R Pr)^2 / Q^2: the total receiver noise from the Q-factor
// measured at received power Pr (eqs. 7-10).
double NoiseVarianceFromQFactor(double q_factor, double responsivity, double received_power);

}  // namespace vlp::boundaries
