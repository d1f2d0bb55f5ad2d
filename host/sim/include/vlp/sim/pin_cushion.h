// Pin-cushion 2-D PSD (multiple-access paper, eqs. 1-2) as the simulator
// uses it: the spot's current split over the anodes and its inverse, both
// from vlp/reference/impact_reference.h (the one double-precision copy).
// Channel order: vlp::Channel (X1, X2, Y1, Y2).
#pragma once

#include "vlp/reference/impact_reference.h"

namespace vlp::sim {

inline void PinCushionSplit(double x_mm, double y_mm, double length_x_mm, double length_y_mm,
                            double share[kChannels]) {
  reference::CornerSplit(x_mm, y_mm, length_x_mm, length_y_mm, share);
}

// Eqs. 1-2: impact point from the four anode amplitudes.
inline void ImpactFromCurrents(const double current[kChannels], double length_x_mm, double length_y_mm,
                               double* x_mm, double* y_mm) {
  const reference::ImpactMm p = reference::ImpactFromCurrents(current, length_x_mm, length_y_mm);
  *x_mm = p.x_mm;
  *y_mm = p.y_mm;
}

}  // namespace vlp::sim
