// The noise of one impact point, from its row: eqs. (1)-(2) of the
// multiple-access paper propagated from the four anodes' tone noise
// (docs/geometry.md "Impact-point noise"). With u = 2x/L_x, v = 2y/L_y, the
// window's broadband SNR S (the row's snr_db) and N_eff = (sum w)^2 / sum w^2
// of the window taper's weights, to first order in the noise:
//   var u = (1+u^2)^2 (1+v^2) / (4 N_eff S)
//   var v = (1+u^2) (1+v^2)^2 / (4 N_eff S)
//   cov(u, v) = u v (1+u^2) (1+v^2) / (4 N_eff S)
// and x = L_x/2 u, y = L_y/2 v. It holds for the coherent estimator of the
// fixed-point methods (iq, goertzel) with white noise of equal power on the
// four anodes.
#pragma once

#include <Eigen/Core>

#include <cstdint>

#include "vlp/geometry/receiver_model.h"
#include "vlp/rows/impact_row.h"

namespace vlp::locate {

// N_eff of a window of n samples with the core's Tukey taper
// (vlp/demod/window_taper.h, its exact Q15 weights): n for a rectangular one.
double EffectiveSamples(uint32_t window_samples, uint16_t taper_permille);

// Covariance (mm^2) of the measured impact point (x, y) on an L_x x L_y PSD,
// snr the linear broadband SNR of the window (signal power over noise power).
Eigen::Matrix2d ImpactCovariance(double x_mm, double y_mm, double length_x_mm, double length_y_mm,
                                 double snr, double effective_samples);

// The same from a row: false (covariance unknown) when the row carries no
// SNR (amplitude and snr both 0, a hand-made file), the PSD or the window
// length is not known, or the SNR is at the estimator's floor.
bool RowImpactCovariance(const rows::ImpactRow& row, double length_x_mm, double length_y_mm,
                         double effective_samples, Eigen::Matrix2d* covariance);

// d(x'', y'')/d(x, y) of the distortion correction (UndistortImpact) at the
// measured point: maps a measured covariance into the undistorted plane,
// where the pose residuals are, as J C J^T.
Eigen::Matrix2d UndistortionJacobian(const geometry::ReceiverIntrinsics<double>& intrinsics, double x_mm,
                                     double y_mm);

}  // namespace vlp::locate
