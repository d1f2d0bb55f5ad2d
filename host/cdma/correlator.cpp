#include "vlp/cdma/correlator.h"

#include <fftw3.h>

#include <cstring>
#include <mutex>

namespace vlp::cdma {
namespace {
std::mutex& PlannerMutex() {
  static std::mutex m;  // FFTW's planner is not thread-safe; execution is.
  return m;
}
}  // namespace

FftCorrelator::FftCorrelator(size_t n) : n_(n) {
  std::lock_guard<std::mutex> lock(PlannerMutex());
  real_ = fftw_alloc_real(n);
  auto* spec = fftw_alloc_complex(n / 2 + 1);
  complex_ = spec;
  forward_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), real_, spec, FFTW_ESTIMATE);
  inverse_ = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec, real_, FFTW_ESTIMATE);
}

FftCorrelator::~FftCorrelator() {
  std::lock_guard<std::mutex> lock(PlannerMutex());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  fftw_destroy_plan(static_cast<fftw_plan>(inverse_));
  fftw_free(real_);
  fftw_free(complex_);
}

std::vector<std::complex<double>> FftCorrelator::Spectrum(const double* x) {
  std::memcpy(real_, x, n_ * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(forward_));
  const auto* spec = static_cast<fftw_complex*>(complex_);
  std::vector<std::complex<double>> out(n_ / 2 + 1);
  for (size_t k = 0; k < out.size(); ++k) out[k] = {spec[k][0], spec[k][1]};
  return out;
}

void FftCorrelator::Correlate(const std::vector<std::complex<double>>& reference_spectrum,
                              const double* signal, double* correlation) {
  std::memcpy(real_, signal, n_ * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(forward_));
  auto* spec = static_cast<fftw_complex*>(complex_);
  const double scale = 1.0 / static_cast<double>(n_);  // FFTW's inverse is unnormalised
  for (size_t k = 0; k < n_ / 2 + 1; ++k) {
    const std::complex<double> s(spec[k][0], spec[k][1]);
    const std::complex<double> r = std::conj(reference_spectrum[k]) * s * scale;
    spec[k][0] = r.real();
    spec[k][1] = r.imag();
  }
  fftw_execute(static_cast<fftw_plan>(inverse_));
  std::memcpy(correlation, real_, n_ * sizeof(double));
}

}  // namespace vlp::cdma
