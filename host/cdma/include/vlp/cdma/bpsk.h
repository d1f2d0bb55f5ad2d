// BPSK spreading of a Kasami code (multiple-access paper, Section 3.2): the chip
// rate equals the carrier frequency, so each chip carries one whole sine period
// and code transitions fall on the sine's zero crossings (phase 0 at chip edges).
#pragma once

#include <cstddef>
#include <vector>

#include "vlp/cdma/kasami.h"

namespace vlp::cdma {

// Value of the spread waveform at time t (s) for a carrier/chip rate f (Hz):
// c[floor(f t) mod L] * sin(2 pi f t). Periodic in t with period L / f.
double BpskValue(const Chips& chips, double frequency_hz, double t_s);

// One sampled stretch of the waveform: samples i = 0..count-1 at t = i/fs - delay_s.
std::vector<double> BpskWaveform(const Chips& chips, double frequency_hz, double sample_rate_hz,
                                 size_t count, double delay_s = 0.0);

}  // namespace vlp::cdma
