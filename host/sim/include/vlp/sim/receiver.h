// Receiver: lens + PSD (geometry from vlp_geometry), photodetection constants,
// front-end bandwidth, ambient light and the ADC.
#pragma once

#include <array>

#include "vlp/geometry/receiver_parameters.h"

namespace vlp::sim {

struct Receiver {
  geometry::ReceiverIntrinsics<double> intrinsics{8.0, 0.0, 0.0, 0.0, 0.0};
  geometry::Misalignment<double> misalignment{0.0, 0.0, 0.0};
  double psd_length_x_mm = 9.0;
  double psd_length_y_mm = 9.0;
  double aperture_area_mm2 = 28.0;  // collecting area A of eq. 1 (lens aperture)
  double responsivity_a_per_w = 0.5;
  double bandwidth_hz = 200e3;      // first-order PSD response; <= 0: none
  double ambient_dc_ua = 0.0;       // total over the four anodes (uniform illumination)
  double flicker_depth = 0.0;       // relative 100 Hz ripple of the ambient light
  double flicker_hz = 100.0;
  int adc_bits = 12;
  double adc_full_scale_ua = 2.0;
};

// One propagation path's spot on the PSD: impact point and received optical power.
struct Spot {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double power_w = 0.0;
};

}  // namespace vlp::sim
