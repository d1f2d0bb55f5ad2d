// Noise level of Appendix A (multiple-access paper): from the noiseless total
// signal power Ps (power of the sum of the four anode signals, DC removed),
//   N0 = Ps / 10^(SNR_dBHz / 10),  Pn = N0 BW,  sigma per channel = sqrt(Pn / 4).
// An SNR in dB is the same with N0 BW replaced by Ps / 10^(SNR_dB / 10).
#pragma once

#include <cstddef>

namespace vlp::sim {

// Power of the DC-free sum of four channel signals of `count` samples each.
double TotalSignalPower(const double* const channels[4], size_t count);

double NoiseSigmaPerChannelDbHz(double total_signal_power, double snr_dbhz, double bandwidth_hz);
double NoiseSigmaPerChannelDb(double total_signal_power, double snr_db);

}  // namespace vlp::sim
