// Optical boundary of an LED's footprint as a threshold angle (optical-
// boundaries paper, Section 3.2): the largest irradiance angle at which a
// receiver on a plane h below the LED still gets the SNR it needs, instead
// of the LED's half or full angle. The channel is eq. 1 (vlp/optics/lambertian.h)
// with d = h / cos(phi); the receiver tilted by t away from the LED sees
// the ray at incidence psi = phi + t (eq. 22).
#pragma once

namespace vlp::boundaries {

struct LinkBudget {
  double half_power_angle_rad = 0;  // LED Phi_1/2 (Lambertian order, eq. 3)
  double transmit_power_w = 0;      // P_t
  double detector_area_m2 = 0;      // A
  double responsivity = 1;          // R (the paper takes 1)
  double concentrator_index = 0;    // n of the concentrator: g = n^2 / sin^2(psi_c) (eq. 2); 0 = none, g = 1
  double field_of_view_rad = 0;     // psi_c
  double noise_variance = 0;        // sigma_t^2, in (R P)^2 units
  double height_m = 0;              // vertical LED-to-receiver-plane distance h
};

// The paper's own link (Table 2): LED2 (VISHAY TSFF 5510: half angle 38 deg,
// 55 mW) and the TSOP 38238 detector (1 cm^2, concentrator n = 1.5, 90 deg
// field of view, responsivity 1), h below the LED, with noise sigma_t^2.
LinkBudget PaperTableTwoLink(double noise_variance, double height_m);

// Eq. 1-3 at irradiance phi with the receiver tilted by tilt (psi = phi + tilt).
double ReceivedPower(const LinkBudget& link, double irradiance_rad, double tilt_rad = 0);
// Eq. 4: (R Pr)^2 / sigma_t^2, linear.
double LinkSnr(const LinkBudget& link, double irradiance_rad, double tilt_rad = 0);

// The threshold angle: the largest phi in [0, pi/2) with LinkSnr >= required
// snr on the whole way out from the strongest point (phi = -tilt for a
// receiver tilted towards the LED, else 0). NaN if even the strongest point
// falls short: the LED gives this receiver no usable footprint.
double ThresholdAngle(const LinkBudget& link, double required_snr, double tilt_rad = 0);

// Eq. 13 for an untilted receiver, solved for phi: cos(phi_th)^(m+3) =
// 2 pi h^2 sigma_t sqrt(SNR) / (R P_t A (m+1) g). NaN where it has no
// solution inside the field of view. The check on ThresholdAngle.
double ThresholdAngleClosedForm(const LinkBudget& link, double required_snr);

// Radius on the receiver plane of the footprint within angle phi: h tan(phi).
double FootprintRadius(const LinkBudget& link, double angle_rad);

}  // namespace vlp::boundaries
