// Multi-channel CDMA despreading of one PSD window and parallel interference
// cancellation (multiple-access paper, Section 3.2, eqs. 15-16).
//
// Every PSD anode sees the same code delays, so the delay of emitter j is the
// peak of the correlation summed over the channels; its amplitude on channel c
// is R_c[delay] / A_j^AC (A^AC = sum r_j^2, the autocorrelation peak), i.e. the
// least-squares amplitude of the reference at that delay.
#pragma once

#include <algorithm>
#include <complex>
#include <memory>
#include <vector>

#include "vlp/cdma/correlator.h"

namespace vlp::cdma {

struct CdmaEstimate {
  long delay_samples = 0;
  std::vector<double> amplitude;  // per channel
};

class CdmaReceiver {
 public:
  // references[j]: one window (n samples) of code j's waveform as received
  // (m_j convolved with the channel response h of eq. 16).
  explicit CdmaReceiver(std::vector<std::vector<double>> references);

  // Step 1 of PIC: correlate each code against the received channels.
  std::vector<CdmaEstimate> Despread(const std::vector<std::vector<double>>& channels);

  // Despread, then `iterations` rounds of eq. 15: for each code i the others'
  // reconstructions a_j r_j(t - tau_j) are subtracted and i is re-estimated.
  std::vector<CdmaEstimate> DespreadWithPic(const std::vector<std::vector<double>>& channels,
                                            int iterations);

  const std::vector<double>& reference(size_t code) const { return references_[code]; }

 private:
  CdmaEstimate Estimate(size_t code, const std::vector<std::vector<double>>& channels);

  size_t n_;
  std::vector<std::vector<double>> references_;
  std::vector<std::vector<std::complex<double>>> spectra_;
  std::vector<double> energy_;
  std::unique_ptr<FftCorrelator> correlator_;
  std::vector<std::vector<double>> scratch_;  // per channel correlation
};

}  // namespace vlp::cdma
