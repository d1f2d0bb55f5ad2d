#include "vlp/sim/noise_level.h"

#include <cmath>

namespace vlp::sim {

double TotalSignalPower(const double* const channels[4], size_t count) {
  if (count == 0) return 0.0;
  double mean = 0.0;
  for (size_t i = 0; i < count; ++i)
    mean += channels[0][i] + channels[1][i] + channels[2][i] + channels[3][i];
  mean /= static_cast<double>(count);
  double power = 0.0;
  for (size_t i = 0; i < count; ++i) {
    const double s = channels[0][i] + channels[1][i] + channels[2][i] + channels[3][i] - mean;
    power += s * s;
  }
  return power / static_cast<double>(count);
}

double NoiseSigmaPerChannelDbHz(double total_signal_power, double snr_dbhz, double bandwidth_hz) {
  const double n0 = total_signal_power / std::pow(10.0, snr_dbhz / 10.0);  // (A1)
  const double pn = n0 * bandwidth_hz;                                       // (A2)
  return std::sqrt(pn / 4.0);                                                // (A3)
}

double NoiseSigmaPerChannelDb(double total_signal_power, double snr_db) {
  return std::sqrt(total_signal_power / std::pow(10.0, snr_db / 10.0) / 4.0);
}

}  // namespace vlp::sim
