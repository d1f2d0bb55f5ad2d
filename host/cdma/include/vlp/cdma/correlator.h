// Circular cross-correlation through the FFT (multiple-access paper, eq. 14):
//   R[tau] = sum_l r[l] s[(l + tau) mod n] = IFFT(conj(FFT(r)) . FFT(s)).
// One object per thread: FFTW plans are made once (under a global lock) and
// executed on the object's own buffers.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

namespace vlp::cdma {

class FftCorrelator {
 public:
  explicit FftCorrelator(size_t n);
  ~FftCorrelator();
  FftCorrelator(const FftCorrelator&) = delete;
  FftCorrelator& operator=(const FftCorrelator&) = delete;

  size_t size() const { return n_; }
  // FFT of a real sequence of size() samples (n/2 + 1 bins).
  std::vector<std::complex<double>> Spectrum(const double* x);
  // R[tau] for tau = 0..n-1, the reference given by its Spectrum().
  void Correlate(const std::vector<std::complex<double>>& reference_spectrum, const double* signal,
                 double* correlation);

 private:
  size_t n_;
  double* real_;
  void* complex_;  // fftw_complex*
  void* forward_;  // fftw_plan
  void* inverse_;  // fftw_plan
};

}  // namespace vlp::cdma
