// Throughput of the replay methods in channel x emitter x samples per second
// on one core: the bank alone on frames in memory, and end to end (WAV file
// read + rows formatted) through RunReplay. Run by tools/bench-replay.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "vlp/capture/wav_writer.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/nco/nco.h"
#include "vlp/receiver/receiver.h"
#include "vlp/replay/replay.h"

namespace {

constexpr double kFs = 1e6;
constexpr uint32_t kWindow = 10000;
constexpr size_t kFrames = 2000000;  // 2 s of capture

double Seconds(const std::function<void()>& f) {
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

std::vector<double> Frequencies(size_t k) {
  std::vector<double> f;
  for (size_t i = 0; i < k; ++i) f.push_back(30000 + 20000.0 * i);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::filesystem::temp_directory_path().string();
  std::vector<vlp::AdcFrame> frames(kFrames);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 30);
  for (size_t t = 0; t < kFrames; ++t)
    for (size_t c = 0; c < 4; ++c)
      frames[t].ch[c] = static_cast<int16_t>(std::lround(800 * std::cos(2 * M_PI * 50000 * t / kFs + c) + g(rng)));
  const std::string wav = dir + "/bench_replay.wav";
  {
    vlp::capture::WavWriter w(wav, kFs, 4);
    w.Write(&frames[0].ch[0], kFrames);
  }
  for (size_t k : {1, 3, 8}) {
    const auto freqs = Frequencies(k);
    vlp::ReceiverConfig rc;
    rc.bank.window_samples = kWindow;
    rc.bank.num_emitters = static_cast<uint8_t>(k);
    vlp::dsp::HostBankConfig hc;
    hc.sample_rate_hz = kFs;
    hc.window_samples = kWindow;
    for (size_t i = 0; i < k; ++i) {
      rc.bank.emitter[i] = {static_cast<uint16_t>(i + 1), vlp::nco::FrequencyWord(freqs[i], kFs)};
      hc.emitters.push_back({static_cast<uint16_t>(i + 1), freqs[i]});
    }
    const double work = 4.0 * k * kFrames;
    int64_t sink = 0;
    const double t_iq = Seconds([&] {
      auto r = std::make_unique<vlp::Receiver<vlp::demod::IqDemodulatorBank>>(rc);
      r->Process(frames.data(), frames.size(), [&](const vlp::Measurement& m) { sink += m.emitter[0].x_nm; });
    });
    const double t_g = Seconds([&] {
      auto r = std::make_unique<vlp::Receiver<vlp::demod::GoertzelBank>>(rc);
      r->Process(frames.data(), frames.size(), [&](const vlp::Measurement& m) { sink += m.emitter[0].x_nm; });
    });
    const double t_fft = Seconds([&] {
      vlp::dsp::FftBank b(hc);
      b.Process(frames.data(), frames.size(), [&](const vlp::dsp::HostWindow& w) { sink += w.window_index; });
    });
    std::printf("cpp bank iq %zu %.4g\n", k, work / t_iq);
    std::printf("cpp bank goertzel %zu %.4g\n", k, work / t_g);
    std::printf("cpp bank fft %zu %.4g\n", k, work / t_fft);
    for (const char* method : {"iq", "goertzel", "fft"}) {
      const std::string cfg = dir + "/bench_replay_" + method + ".toml";
      {
        std::ofstream c(cfg);
        c << "window_samples = " << kWindow << "\nmethod = \"" << method
          << "\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n";
        for (size_t i = 0; i < k; ++i) c << "[[emitter]]\nid = " << i + 1 << "\nfrequency_hz = " << freqs[i] << "\n";
      }
      const double t = Seconds([&] {
        vlp::replay::ReplayOptions o;
        o.capture_path = wav;
        o.config_path = cfg;
        std::ostringstream out, log;
        vlp::replay::RunReplay(o, out, log);
        sink += static_cast<int64_t>(out.str().size());
      });
      std::printf("cpp e2e %s %zu %.4g\n", method, k, work / t);
    }
    if (sink == 42) std::printf(" ");
  }
  std::filesystem::remove(wav);
  return 0;
}
