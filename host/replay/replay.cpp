#include "vlp/replay/replay.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "vlp/capture/open_capture.h"
#include "vlp/cdma/cdma_bank.h"
#include "vlp/common/error.h"
#include "vlp/common/progress.h"
#include "vlp/config/receiver_config.h"
#include "vlp/demod/kernel_set.h"
#include "vlp/dsp/bandpass_bank.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/kernels/kernel_selection.h"
#include "vlp/receiver/receiver.h"
#include "vlp/rows/receiver_rows.h"

namespace vlp::replay {
namespace {

// The configured frequency in the rows' unit (mHz).
uint32_t FrequencyMhz(double hz) { return static_cast<uint32_t>(std::llround(hz * 1000)); }

// A host double rounded to an integer field, saturating at the field's range.
template <class T>
T ToInt(double v) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (!(v >= lo)) return std::numeric_limits<T>::min();  // NaN too
  if (v >= hi) return std::numeric_limits<T>::max();
  return static_cast<T>(std::llround(v));
}

// Feeds frames to the method; emits rows.
class Method {
 public:
  virtual ~Method() = default;
  virtual void Process(const AdcFrame* frames, size_t n) = 0;
};

// iq / goertzel: the firmware's receiver, unchanged.
template <class Bank>
class FixedPointMethod : public Method {
 public:
  FixedPointMethod(const ReceiverConfig& rc, const config::ReceiverFile& file, double fs, rows::ImpactRowWriter& out,
                   ReplaySummary& summary)
      : receiver_(std::make_unique<Receiver<Bank>>(rc)), file_(file), fs_(fs), out_(out), summary_(summary) {}

  void Process(const AdcFrame* frames, size_t n) override {
    receiver_->Process(frames, n, [&](const Measurement& m) {
      ++summary_.windows;
      for (size_t k = 0; k < m.num_emitters; ++k) {
        out_.Write(rows::RowOfMeasurement(m, k, FrequencyMhz(file_.emitters[k].frequency_hz), fs_));
        ++summary_.rows;
      }
    });
  }

 private:
  std::unique_ptr<Receiver<Bank>> receiver_;  // large tables: on the heap
  const config::ReceiverFile& file_;
  double fs_;
  rows::ImpactRowWriter& out_;
  ReplaySummary& summary_;
};

// fft / bpf / cdma: host doubles, same row semantics and flags. `extra`:
// what a bank needs beyond HostBankConfig (cdma: the codes).
template <class Bank>
class HostMethod : public Method {
 public:
  template <class... Extra>
  HostMethod(const ReceiverConfig& rc, const config::ReceiverFile& file, double fs, rows::ImpactRowWriter& out,
             ReplaySummary& summary, const Extra&... extra)
      : bank_(HostConfig(rc, file, fs), extra...), rc_(rc), file_(file), fs_(fs), out_(out), summary_(summary) {}

  static dsp::HostBankConfig HostConfig(const ReceiverConfig& rc, const config::ReceiverFile& file, double fs) {
    dsp::HostBankConfig h;
    h.sample_rate_hz = fs;
    h.window_samples = file.window_samples;
    for (const auto& e : file.emitters) h.emitters.push_back({e.id, e.frequency_hz});
    h.estimator = file.estimator;
    h.clip_low = rc.bank.clip_low;
    h.clip_high = rc.bank.clip_high;
    return h;
  }

  Bank& bank() { return bank_; }

  void Process(const AdcFrame* frames, size_t n) override {
    bank_.Process(frames, n, [&](const dsp::HostWindow& w) {
      ++summary_.windows;
      for (size_t k = 0; k < w.num_emitters; ++k) {
        const dsp::HostEmitterWindow& e = w.emitter[k];
        const dsp::HostMeasurement m = dsp::MeasureEmitter(w, k, file_.length_x_mm, file_.length_y_mm,
                                                           rc_.detection_multiple_q16 / 65536.0);
        // Quantized to the receiver's integer units (docs/impact-rows.md says what that keeps).
        rows::ImpactRow r;
        r.window = static_cast<uint32_t>(w.window_index);
        r.first_sample = w.first_sample;
        r.t_ns = rows::WindowStartNs(w.first_sample, fs_);
        r.emitter = e.id;
        r.frequency_mhz = FrequencyMhz(file_.emitters[k].frequency_hz);
        r.x_nm = ToInt<int32_t>(m.x_mm * 1e6);
        r.y_nm = ToInt<int32_t>(m.y_mm * 1e6);
        r.amplitude_q8 = ToInt<uint32_t>(e.amplitude * 256);
        for (size_t c = 0; c < kChannels; ++c) r.channel_amplitude_q8[c] = ToInt<uint32_t>(e.channel_amplitude[c] * 256);
        r.snr_cb = ToInt<int16_t>(m.snr_db * 100);
        uint16_t flags = 0;
        if (w.clipped_samples > 0) flags |= kFlagClipped;
        if (!m.valid) flags |= kFlagInvalid;
        if (m.off_psd) flags |= kFlagOffPsd;
        if (e.amplitude * 256 < rc_.min_amplitude_q8 || m.snr_db * 100 < rc_.min_snr_cb) flags |= kFlagLowSignal;
        if (e.amplitude < m.detection_threshold) flags |= kFlagNotDetected;
        r.flags = flags;
        r.clipped_samples = static_cast<uint32_t>(w.clipped_samples);
        out_.Write(r);
        ++summary_.rows;
      }
    });
  }

 private:
  Bank bank_;
  const ReceiverConfig& rc_;
  const config::ReceiverFile& file_;
  double fs_;
  rows::ImpactRowWriter& out_;
  ReplaySummary& summary_;
};

cdma::CdmaCodes CodesOf(const config::ReceiverParams& p) {
  cdma::CdmaCodes codes;
  codes.kasami_bits = p.kasami_bits;
  for (size_t k = 0; k < p.num_emitters; ++k) codes.kasami_index.push_back(p.emitter[k].kasami_index);
  return codes;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

ReplaySummary RunReplay(const ReplayOptions& options, std::ostream& out, std::ostream& log) {
  const config::ReceiverFile file = config::LoadReceiverConfig(options.config_path);
  auto reader = capture::OpenCapture(options.capture_path, options.sample_rate_hz);
  const double fs = reader->sample_rate_hz();
  const ReceiverConfig rc = config::BuildReceiverConfig(file, fs);
  const uint64_t n = file.window_samples;
  const std::string& capture_name = reader->name();
  if (!reader->note().empty()) log << "vlp: note: " << capture_name << ": " << reader->note() << "\n";
  const auto too_short = [&](uint64_t frames) {
    return Error(options.config_path, "window_samples = " + std::to_string(n) + " is longer than the capture " +
                                          capture_name + " (" + std::to_string(frames) + " frames)");
  };
  const auto warn_skipped = [&](uint64_t frames) {
    log << "vlp: warning: " << capture_name << ": last " << frames << " frames (a partial window of " << n
        << ") skipped\n";
  };
  // A capture of unknown length (a pipe) is read to its end; its partial
  // last window is fed to the method too, which emits nothing for it.
  const std::optional<uint64_t> total = reader->total_frames();
  ReplaySummary summary;
  if (total && *total < n) throw too_short(*total);
  const uint64_t usable = total ? *total - *total % n : UINT64_MAX;
  if (total) {
    summary.frames_skipped = *total - usable;
    if (summary.frames_skipped > 0) warn_skipped(summary.frames_skipped);
  }

  // iq / goertzel: the same bank code with the kernel set VLP_KERNEL picks
  // (else the best this CPU has; identical bits, tests/host/kernels).
  const kernels::KernelSelection kernel_set = kernels::KernelSetFromEnvironment();
  auto rows = std::make_unique<rows::ImpactRowWriter>(
      out, options.format, rows::kImpactColumns | (options.channel_amplitudes ? rows::kChannelAmplitudeColumns : 0u));
  rows->Header();
  std::unique_ptr<Method> method;
  switch (file.method) {
    case config::Method::kIq:
      method = kernels::WithKernelSet(kernel_set, [&](auto k) -> std::unique_ptr<Method> {
        return std::make_unique<FixedPointMethod<demod::IqBankFor<decltype(k)>>>(rc, file, fs, *rows, summary);
      });
      break;
    case config::Method::kGoertzel:
      method = kernels::WithKernelSet(kernel_set, [&](auto k) -> std::unique_ptr<Method> {
        return std::make_unique<FixedPointMethod<demod::GoertzelBankFor<decltype(k)>>>(rc, file, fs, *rows, summary);
      });
      break;
    case config::Method::kFft: {
      auto fft = std::make_unique<HostMethod<dsp::FftBank>>(rc, file, fs, *rows, summary);
      for (size_t k = 0; k < file.emitters.size(); ++k) {
        const double off = fft->bank().off_bin(k);
        if (std::fabs(off) > 0.05)
          log << "vlp: warning: " << options.config_path << ": fft: emitter " << file.emitters[k].id << " at "
              << Num(file.emitters[k].frequency_hz) << " Hz is " << Num(off) << " bins off bin "
              << fft->bank().bin(k) << "; read at the nearest bin\n";
      }
      method = std::move(fft);
      break;
    }
    case config::Method::kBpf:
      method = std::make_unique<HostMethod<dsp::BandPassBank>>(rc, file, fs, *rows, summary);
      break;
    case config::Method::kCdma:
      method = std::make_unique<HostMethod<cdma::CdmaBank>>(rc, file, fs, *rows, summary, CodesOf(file.params));
      break;
  }

  std::vector<AdcFrame> block(options.block_frames);
  std::optional<Progress> progress;
  // A stream of unknown length (a pipe, a placeholder size) has no total.
  if (options.progress) progress.emplace("replay", total ? static_cast<size_t>(usable) : 0, "frames");
  while (summary.frames_processed < usable) {
    const uint64_t want = std::min<uint64_t>(block.size(), usable - summary.frames_processed);
    const size_t got = reader->Read(block.data(), static_cast<size_t>(want));
    if (got == 0) {
      if (!total) break;
      throw Error(capture_name, "capture ended early at frame " + std::to_string(summary.frames_processed));
    }
    method->Process(block.data(), got);
    summary.frames_processed += got;
    if (progress) progress->Update(static_cast<size_t>(summary.frames_processed));
  }
  if (!total) {
    if (summary.frames_processed < n) throw too_short(summary.frames_processed);
    summary.frames_skipped = summary.frames_processed % n;
    summary.frames_processed -= summary.frames_skipped;
    if (summary.frames_skipped > 0) warn_skipped(summary.frames_skipped);
  }
  if (progress) progress->Finish();
  if (reader->clamped_samples() > 0)
    log << "vlp: warning: " << capture_name << ": " << reader->clamped_samples()
        << " samples beyond int16 were clamped when converting from " << reader->sample_format() << "\n";
  out.flush();
  if (!out) throw Error(capture_name, "writing the output failed");
  return summary;
}

}  // namespace vlp::replay
