// Receiver: lens + PSD (the optics of vlp_optics), photodetection constants,
// front-end bandwidth, ambient light and the ADC.
#pragma once

#include <array>

#include "vlp/optics/wall_reflection.h"

namespace vlp::sim {

// The optics (lens, misalignment, PSD area, aperture: vlp_optics's, the
// model locate shares), then what the simulator adds.
struct Receiver : optics::Optics {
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
