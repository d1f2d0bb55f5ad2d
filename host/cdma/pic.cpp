#include "vlp/cdma/pic.h"

#include "vlp/common/error.h"

namespace vlp::cdma {

CdmaReceiver::CdmaReceiver(std::vector<std::vector<double>> references)
    : references_(std::move(references)) {
  if (references_.empty()) throw vlp::Error("cdma", "no reference codes");
  n_ = references_[0].size();
  correlator_ = std::make_unique<FftCorrelator>(n_);
  for (const auto& r : references_) {
    if (r.size() != n_) throw vlp::Error("cdma", "reference codes differ in length");
    spectra_.push_back(correlator_->Spectrum(r.data()));
    double e = 0.0;
    for (double v : r) e += v * v;
    energy_.push_back(e);
  }
}

CdmaEstimate CdmaReceiver::Estimate(size_t code, const std::vector<std::vector<double>>& channels) {
  scratch_.resize(channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].size() != n_) throw vlp::Error("cdma", "window length differs from the code");
    scratch_[c].resize(n_);
    correlator_->Correlate(spectra_[code], channels[c].data(), scratch_[c].data());
  }
  long best = 0;
  double best_value = -1e300;
  for (size_t tau = 0; tau < n_; ++tau) {
    double sum = 0.0;
    for (const auto& r : scratch_) sum += r[tau];
    if (sum > best_value) {
      best_value = sum;
      best = static_cast<long>(tau);
    }
  }
  CdmaEstimate e;
  e.delay_samples = best;
  for (const auto& r : scratch_) e.amplitude.push_back(r[static_cast<size_t>(best)] / energy_[code]);
  return e;
}

std::vector<CdmaEstimate> CdmaReceiver::Despread(const std::vector<std::vector<double>>& channels) {
  std::vector<CdmaEstimate> out;
  for (size_t j = 0; j < references_.size(); ++j) out.push_back(Estimate(j, channels));
  return out;
}

std::vector<CdmaEstimate> CdmaReceiver::DespreadWithPic(
    const std::vector<std::vector<double>>& channels, int iterations) {
  std::vector<CdmaEstimate> est = Despread(channels);
  const size_t codes = references_.size();
  std::vector<std::vector<double>> total(channels.size(), std::vector<double>(n_));
  std::vector<std::vector<double>> cleaned(channels.size(), std::vector<double>(n_));
  for (int it = 0; it < iterations; ++it) {
    // Sum of all reconstructions a_j r_j(t - tau_j) (eqs. 15-16) per channel.
    for (auto& t : total) std::fill(t.begin(), t.end(), 0.0);
    for (size_t j = 0; j < codes; ++j) {
      const long d = est[j].delay_samples;
      for (size_t c = 0; c < channels.size(); ++c) {
        const double a = est[j].amplitude[c];
        for (size_t l = 0; l < n_; ++l) total[c][(l + static_cast<size_t>(d)) % n_] += a * references_[j][l];
      }
    }
    std::vector<CdmaEstimate> next;
    for (size_t i = 0; i < codes; ++i) {
      const long d = est[i].delay_samples;
      for (size_t c = 0; c < channels.size(); ++c) {
        const double a = est[i].amplitude[c];
        for (size_t l = 0; l < n_; ++l) cleaned[c][l] = channels[c][l] - total[c][l];
        // add back code i's own reconstruction: only the others are removed
        for (size_t l = 0; l < n_; ++l) cleaned[c][(l + static_cast<size_t>(d)) % n_] += a * references_[i][l];
      }
      next.push_back(Estimate(i, cleaned));
    }
    est = std::move(next);
  }
  return est;
}

}  // namespace vlp::cdma
