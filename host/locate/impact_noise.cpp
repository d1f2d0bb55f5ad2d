#include "vlp/locate/impact_noise.h"

#include <cmath>

#include "vlp/demod/window_taper.h"
#include "vlp/impact/snr_estimate.h"

namespace vlp::locate {

double EffectiveSamples(uint32_t window_samples, uint16_t taper_permille) {
  if (window_samples == 0) return 0.0;
  const demod::WindowTaper taper(window_samples, taper_permille);
  double sum = 0, sum_sq = 0;
  for (uint32_t p = 0; p < window_samples; p = taper.tapered(p) ? p + 1 : taper.next_boundary(p)) {
    if (taper.tapered(p)) {
      const double w = taper.WeightQ15(p) / 32768.0;
      sum += w;
      sum_sq += w * w;
    } else {  // a run of unit weights up to the next boundary
      const double run = taper.next_boundary(p) - p;
      sum += run;
      sum_sq += run;
    }
  }
  return sum_sq > 0 ? sum * sum / sum_sq : 0.0;
}

Eigen::Matrix2d ImpactCovariance(double x_mm, double y_mm, double length_x_mm, double length_y_mm, double snr,
                                 double effective_samples) {
  const double u = 2 * x_mm / length_x_mm, v = 2 * y_mm / length_y_mm;
  const double a = 1 + u * u, b = 1 + v * v;
  const double k = 1.0 / (4 * effective_samples * snr);
  const double hx = length_x_mm / 2, hy = length_y_mm / 2;
  Eigen::Matrix2d c;
  c(0, 0) = hx * hx * a * a * b * k;
  c(1, 1) = hy * hy * a * b * b * k;
  c(0, 1) = c(1, 0) = hx * hy * u * v * a * b * k;
  return c;
}

bool RowImpactCovariance(const rows::ImpactRow& row, double length_x_mm, double length_y_mm,
                         double effective_samples, Eigen::Matrix2d* covariance) {
  if (row.amplitude_q8 == 0 && row.snr_cb == 0) return false;  // no SNR in the row
  if (row.snr_cb <= impact::kSnrFloorCb) return false;
  if (!(std::isfinite(length_x_mm) && std::isfinite(length_y_mm) && effective_samples > 0)) return false;
  const double snr = std::pow(10.0, row.snr_cb / 1000.0);
  *covariance = ImpactCovariance(row.x_nm / 1e6, row.y_nm / 1e6, length_x_mm, length_y_mm, snr, effective_samples);
  return true;
}

Eigen::Matrix2d UndistortionJacobian(const geometry::ReceiverIntrinsics<double>& in, double x_mm, double y_mm) {
  const double dx = x_mm - in.cx_mm, dy = y_mm - in.cy_mm;
  const double r2 = dx * dx + dy * dy;
  const double s = 1 - (in.k1 * r2 + in.k2 * r2 * r2);
  const double g = -2 * (in.k1 + 2 * in.k2 * r2);  // d s / d(r^2) times 2
  Eigen::Matrix2d j;
  j << s + g * dx * dx, g * dx * dy, g * dx * dy, s + g * dy * dy;
  return j;
}

}  // namespace vlp::locate
