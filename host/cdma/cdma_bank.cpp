#include "vlp/cdma/cdma_bank.h"

#include <cmath>
#include <numeric>
#include <string>

#include "vlp/cdma/bpsk.h"
#include "vlp/cdma/pic.h"
#include "vlp/common/error.h"

namespace vlp::cdma {
namespace {

void RemoveMean(std::vector<double>& x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  for (double& v : x) v -= mean;
}

}  // namespace

CdmaBank::CdmaBank(const dsp::HostBankConfig& config, const CdmaCodes& codes)
    : config_(config), channels_(kChannels, std::vector<double>(config.window_samples)) {
  if (codes.kasami_index.size() != config_.emitters.size())
    throw Error("cdma", "one kasami_index per emitter is needed");
  const std::vector<Chips> set = KasamiSmallSet(codes.kasami_bits);
  for (uint16_t index : codes.kasami_index) {
    if (index >= set.size())
      throw Error("cdma", "kasami_index " + std::to_string(index) + " beyond the small set of " +
                              std::to_string(set.size()) + " codes");
    chips_.push_back(set[index]);
  }
}

void CdmaBank::Process(const AdcFrame* frames, size_t n, const dsp::HostWindowSink& sink) {
  for (size_t t = 0; t < n; ++t) {
    const AdcFrame& f = frames[t];
    for (size_t c = 0; c < kChannels; ++c) channels_[c][position_] = f.ch[c];
    stats_.Add(f, config_.clip_low, config_.clip_high);
    if (++position_ == config_.window_samples) EmitWindow(sink);
  }
}

std::vector<double> CdmaBank::Reference(size_t k, uint64_t first_sample, double delay_samples) const {
  const double fs = config_.sample_rate_hz;
  std::vector<double> r = BpskWaveform(chips_[k], config_.emitters[k].frequency_hz, fs, config_.window_samples,
                                       (delay_samples - static_cast<double>(first_sample)) / fs);
  RemoveMean(r);  // orthogonal to the DC the channels keep
  return r;
}

double CdmaBank::Correlation(const std::vector<double>& reference) const {
  double sum = 0;
  for (const auto& x : channels_) sum += std::inner_product(x.begin(), x.end(), reference.begin(), 0.0);
  return sum;
}

void CdmaBank::EmitWindow(const dsp::HostWindowSink& sink) {
  const uint32_t n = config_.window_samples;
  dsp::HostWindow w = StartHostWindow(config_, next_window_);
  for (auto& c : channels_) RemoveMean(c);
  // Pass 1: each code's waveform over this window's samples (its phase moves
  // on from window to window unless N is a whole number of code periods);
  // the correlation peak gives each code's delay in whole samples.
  std::vector<std::vector<double>> references;
  for (size_t k = 0; k < chips_.size(); ++k) references.push_back(Reference(k, w.first_sample, 0.0));
  const std::vector<CdmaEstimate> coarse = CdmaReceiver(references).Despread(channels_);
  // Pass 2: the delay to a fraction of a sample. A lag of a fraction of a
  // sample (the PSD's response at the chip rate) left in would leave a tenth
  // of each code uncancelled at 10 samples per chip. Near its peak the
  // correlation is A cos(omega (tau - delay)), omega = 2 pi f / fs, so three
  // samples of it around the peak give the delay.
  for (size_t k = 0; k < chips_.size(); ++k) {
    double d = static_cast<double>(coarse[k].delay_samples);
    if (d > n / 2.0) d -= n;  // circular: a small lead, not a long lag
    const double omega = 2 * M_PI * config_.emitters[k].frequency_hz / config_.sample_rate_hz;
    const double minus = Correlation(Reference(k, w.first_sample, d - 1));
    const double centre = Correlation(Reference(k, w.first_sample, d));
    const double plus = Correlation(Reference(k, w.first_sample, d + 1));
    const double fraction = std::atan2((plus - minus) / (2 * std::sin(omega)), centre) / omega;
    if (std::isfinite(fraction) && std::fabs(fraction) < 1) d += fraction;
    references[k] = Reference(k, w.first_sample, d);
  }
  CdmaReceiver receiver(std::move(references));
  const std::vector<CdmaEstimate> est = receiver.DespreadWithPic(channels_, kPicIterations);
  for (size_t k = 0; k < w.num_emitters; ++k) {
    dsp::HostEmitterWindow& e = w.emitter[k];
    double total = 0;
    for (size_t c = 0; c < kChannels; ++c) total += est[k].amplitude[c];
    for (size_t c = 0; c < kChannels; ++c) {
      const double a = est[k].amplitude[c];  // peak of the BPSK sine, LSB
      e.channel_amplitude[c] = std::fabs(a);
      // Coherent: the projection on the common code (signed, as the fft
      // bank's z * conj(total)); magnitude: |a| per channel.
      e.current[c] = config_.estimator == impact::Estimator::kCoherent ? a * total : std::fabs(a);
    }
    e.amplitude = std::fabs(total);
  }
  stats_.Finish(n, &w);
  // The codes over a window are not orthogonal (partial periods; Kasami
  // cross-correlation), so the window's variance less the codes' powers,
  // which MeasureEmitter takes for the noise, is off by their cross terms,
  // often by more than the noise. What is left after removing every code's
  // reconstruction is the noise: the variance handed on is that residual
  // plus the codes' powers, so that MeasureEmitter's SNR sees it.
  for (size_t c = 0; c < kChannels; ++c) {
    std::vector<double> residual = channels_[c];
    for (size_t k = 0; k < w.num_emitters; ++k) {
      const size_t d = static_cast<size_t>(est[k].delay_samples);
      const std::vector<double>& r = receiver.reference(k);
      for (size_t l = 0; l < n; ++l) residual[(l + d) % n] -= est[k].amplitude[c] * r[l];
    }
    double variance = std::inner_product(residual.begin(), residual.end(), residual.begin(), 0.0) / n;
    for (size_t k = 0; k < w.num_emitters; ++k) variance += w.emitter[k].channel_amplitude[c] * w.emitter[k].channel_amplitude[c] / 2;
    w.channel_variance[c] = variance;
  }
  sink(w);
  position_ = 0;
  ++next_window_;
}

}  // namespace vlp::cdma
