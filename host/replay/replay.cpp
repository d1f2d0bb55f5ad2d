#include "vlp/replay/replay.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "vlp/capture/open_capture.h"
#include "vlp/common/error.h"
#include "vlp/config/receiver_config.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/dsp/bandpass_bank.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/kernels/avx2_channel_stats.h"
#include "vlp/kernels/avx2_mix_kernel.h"
#include "vlp/kernels/avx2_resonator_kernel.h"
#include "vlp/kernels/kernel_selection.h"
#include "vlp/receiver/receiver.h"

namespace vlp::replay {
namespace {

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
  FixedPointMethod(const ReceiverConfig& rc, const config::ReceiverFile& file, double fs, RowWriter& out,
                   ReplaySummary& summary)
      : receiver_(std::make_unique<Receiver<Bank>>(rc)), file_(file), fs_(fs), out_(out), summary_(summary) {}

  void Process(const AdcFrame* frames, size_t n) override {
    receiver_->Process(frames, n, [&](const Measurement& m) {
      ++summary_.windows;
      for (size_t k = 0; k < m.num_emitters; ++k) {
        const EmitterMeasurement& e = m.emitter[k];
        ReplayRow r;
        r.window = m.window_index;
        r.first_sample = m.first_sample;
        r.t_s = static_cast<double>(m.first_sample) / fs_;
        r.emitter = e.id;
        r.frequency_hz = file_.emitters[k].frequency_hz;
        r.x_mm = e.x_nm * 1e-6;
        r.y_mm = e.y_nm * 1e-6;
        r.amplitude = e.amplitude_q8 / 256.0;
        for (size_t c = 0; c < kChannels; ++c) r.channel_amplitude[c] = e.channel_amplitude_q8[c] / 256.0;
        r.snr_db = e.snr_cb / 100.0;
        r.flags = e.flags;
        r.clipped_samples = m.clipped_samples;
        out_.Write(r);
        ++summary_.rows;
      }
    });
  }

 private:
  std::unique_ptr<Receiver<Bank>> receiver_;  // large tables: on the heap
  const config::ReceiverFile& file_;
  double fs_;
  RowWriter& out_;
  ReplaySummary& summary_;
};

// fft / bpf: host doubles, same row semantics and flags.
template <class Bank>
class HostMethod : public Method {
 public:
  HostMethod(const ReceiverConfig& rc, const config::ReceiverFile& file, double fs, RowWriter& out,
             ReplaySummary& summary)
      : bank_(HostConfig(rc, file, fs)), rc_(rc), file_(file), fs_(fs), out_(out), summary_(summary) {}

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
        const dsp::HostMeasurement m = dsp::MeasureEmitter(w, k, file_.length_x_mm, file_.length_y_mm);
        ReplayRow r;
        r.window = w.window_index;
        r.first_sample = w.first_sample;
        r.t_s = static_cast<double>(w.first_sample) / fs_;
        r.emitter = e.id;
        r.frequency_hz = file_.emitters[k].frequency_hz;
        r.x_mm = m.x_mm;
        r.y_mm = m.y_mm;
        r.amplitude = e.amplitude;
        for (size_t c = 0; c < kChannels; ++c) r.channel_amplitude[c] = e.channel_amplitude[c];
        r.snr_db = m.snr_db;
        uint16_t flags = 0;
        if (w.clipped_samples > 0) flags |= kFlagClipped;
        if (!m.valid) flags |= kFlagInvalid;
        if (e.amplitude * 256 < rc_.min_amplitude_q8 || m.snr_db * 100 < rc_.min_snr_cb) flags |= kFlagLowSignal;
        r.flags = flags;
        r.clipped_samples = w.clipped_samples;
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
  RowWriter& out_;
  ReplaySummary& summary_;
};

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
  const uint64_t total = reader->total_frames();
  if (total < n)
    throw Error(options.config_path, "window_samples = " + std::to_string(n) + " is longer than the capture " +
                                         options.capture_path + " (" + std::to_string(total) + " frames)");
  ReplaySummary summary;
  const uint64_t usable = total - total % n;
  summary.frames_skipped = total - usable;
  if (summary.frames_skipped > 0)
    log << "vlp: warning: " << options.capture_path << ": last " << summary.frames_skipped
        << " frames (a partial window of " << n << ") skipped\n";

  // iq / goertzel: the same bank code with the portable or the AVX2 kernel
  // (identical bits, tests/host/kernels); VLP_KERNEL=portable forces the former.
  const bool avx2 = kernels::KernelSetFromEnvironment() == kernels::KernelSet::kAvx2;
  auto rows = RowWriter::Create(options.format, out);
  std::unique_ptr<Method> method;
  switch (file.method) {
    case config::Method::kIq:
      if (avx2)
        method = std::make_unique<FixedPointMethod<demod::BasicIqDemodulatorBank<kernels::Avx2MixKernel, kernels::Avx2ChannelStats>>>(
            rc, file, fs, *rows, summary);
      else
        method = std::make_unique<FixedPointMethod<demod::IqDemodulatorBank>>(rc, file, fs, *rows, summary);
      break;
    case config::Method::kGoertzel:
      if (avx2)
        method = std::make_unique<FixedPointMethod<demod::BasicGoertzelBank<kernels::Avx2ResonatorKernel, kernels::Avx2ChannelStats>>>(
            rc, file, fs, *rows, summary);
      else
        method = std::make_unique<FixedPointMethod<demod::GoertzelBank>>(rc, file, fs, *rows, summary);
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
  }

  std::vector<AdcFrame> block(options.block_frames);
  auto last_progress = std::chrono::steady_clock::now();
  while (summary.frames_processed < usable) {
    const uint64_t want = std::min<uint64_t>(block.size(), usable - summary.frames_processed);
    const size_t got = reader->Read(block.data(), static_cast<size_t>(want));
    if (got == 0) throw Error(options.capture_path, "capture ended early at frame " + std::to_string(summary.frames_processed));
    method->Process(block.data(), got);
    summary.frames_processed += got;
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(250)) {
        last_progress = now;
        log << "\rreplay: " << (100 * summary.frames_processed / usable) << "% (" << summary.windows
            << " windows)" << std::flush;
      }
    }
  }
  if (options.progress) log << "\rreplay: 100% (" << summary.windows << " windows)\n";
  if (reader->clamped_samples() > 0)
    log << "vlp: warning: " << options.capture_path << ": " << reader->clamped_samples()
        << " samples beyond int16 were clamped when converting from " << reader->sample_format() << "\n";
  out.flush();
  if (!out) throw Error(options.capture_path, "writing the output failed");
  return summary;
}

}  // namespace vlp::replay
