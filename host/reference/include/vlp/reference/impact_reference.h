// Eqs. (1)-(2) of the multiple-access paper in double precision, with the
// same two current estimators as vlp/impact/impact_point.h.
#pragma once

#include <complex>

#include "vlp/ring/adc_frame.h"

namespace vlp::reference {

struct ImpactMm {
  double x_mm = 0;
  double y_mm = 0;
};

inline ImpactMm ImpactFromCurrents(const double w[kChannels], double length_x_mm,
                                   double length_y_mm) {
  const double sum = w[kX1] + w[kX2] + w[kY1] + w[kY2];
  return {length_x_mm / 2 * ((w[kX2] + w[kY1]) - (w[kX1] + w[kY2])) / sum,
          length_y_mm / 2 * ((w[kX2] + w[kY2]) - (w[kX1] + w[kY1])) / sum};
}

// Coherent: projection of each channel on the common phase.
inline ImpactMm CoherentImpact(const std::complex<double> z[kChannels], double length_x_mm,
                               double length_y_mm) {
  std::complex<double> total = 0;
  for (std::size_t c = 0; c < kChannels; ++c) total += z[c];
  double w[kChannels];
  for (std::size_t c = 0; c < kChannels; ++c) w[c] = std::real(z[c] * std::conj(total));
  return ImpactFromCurrents(w, length_x_mm, length_y_mm);
}

// Magnitude: |Z_c| per channel, the paper's RMS estimator.
inline ImpactMm MagnitudeImpact(const std::complex<double> z[kChannels], double length_x_mm,
                                double length_y_mm) {
  double w[kChannels];
  for (std::size_t c = 0; c < kChannels; ++c) w[c] = std::abs(z[c]);
  return ImpactFromCurrents(w, length_x_mm, length_y_mm);
}

// Pin-cushion current split consistent with eqs. (1)-(2): the anode weights
// of a spot at (x, y); they sum to 1 (see docs/geometry.md).
inline void CornerSplit(double x_mm, double y_mm, double length_x_mm, double length_y_mm,
                        double w[kChannels]) {
  const double u = 2 * x_mm / length_x_mm, v = 2 * y_mm / length_y_mm;
  w[kX1] = (1 - u) * (1 - v) / 4;
  w[kX2] = (1 + u) * (1 + v) / 4;
  w[kY1] = (1 + u) * (1 - v) / 4;
  w[kY2] = (1 - u) * (1 + v) / 4;
}

}  // namespace vlp::reference
