// Throughput of the replay methods in channel x emitter x samples per second
// on one core: the bank alone on frames in memory, and end to end (WAV file
// read + rows formatted) through RunReplay. Run by tools/bench-replay.
// The banks run with the kernels replay picks (vlp/kernels) and, for
// comparison, with the portable kernels; for K = 1 IQ the bank's parts are
// also timed alone (kernel, deinterleave copy, channel statistics).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "vlp/capture/wav_writer.h"
#include "vlp/config/receiver_toml.h"
#include "vlp/demod/kernel_set.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/kernels/avx2_front_end.h"
#include "vlp/kernels/avx2_mix_kernel.h"
#include "vlp/kernels/avx2_resonate_rotate_kernel.h"
#include "vlp/kernels/kernel_selection.h"
#include "vlp/nco/nco.h"
#include "vlp/receiver/receiver.h"
#include "vlp/replay/replay.h"

namespace {

constexpr double kFs = 1e6;
constexpr uint32_t kWindow = 10000;
constexpr size_t kFrames = 2000000;  // 2 s of capture

// VLP_BENCH_CLOCK=cpu: this thread's CPU time (user + system), which other
// processes sharing the core do not inflate; otherwise wall time.
bool UseCpuClock() {
  const char* clock = std::getenv("VLP_BENCH_CLOCK");
  return clock != nullptr && std::string(clock) == "cpu";
}

double Now() {
  static const bool cpu = UseCpuClock();
  if (cpu) {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Seconds(const std::function<void()>& f) {
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const double t0 = Now();
    f();
    best = std::min(best, Now() - t0);
  }
  return best;
}

std::vector<double> Frequencies(size_t k) {
  std::vector<double> f;
  for (size_t i = 0; i < k; ++i) f.push_back(30000 + 20000.0 * i);
  return f;
}

// Kernels that do no work (the compiler must still produce what they would
// read): the bank with them costs everything but the kernel, the ceiling any
// kernel can reach inside this bank.
struct NoMixKernel : vlp::demod::SplitTableMixKernel<NoMixKernel> {
  using SplitTableMixKernel::Mix;
  __attribute__((noinline)) static vlp::demod::DotPair Mix(const int16_t* x, const int16_t*, const int16_t*, size_t) {
    asm volatile("" : : "r"(x) : "memory");
    return {};
  }
};
struct NoResonateRotateKernel {
  __attribute__((noinline)) static void Run(const int32_t (*input)[vlp::kChannels], uint32_t, const int32_t*, int32_t*,
                                            int32_t*, size_t) {
    asm volatile("" : : "r"(input) : "memory");
  }
  static constexpr bool RunsRows(int) { return true; }
  __attribute__((noinline)) static void RunRows(const int16_t* rows, size_t, int, uint32_t, const int32_t*, int32_t*,
                                                int32_t*, size_t) {
    asm volatile("" : : "r"(rows) : "memory");
  }
  // The rotation is the bank's per-run work, not the kernel's: kept.
  static void AddRuns(uint32_t last, const uint32_t* word, const vlp::nco::CosSin* step, int32_t* s1, int32_t* s2,
                      vlp::demod::ChannelIq (*sums)[vlp::kChannels], size_t count) {
    vlp::demod::PortableResonateRotateKernel::AddRuns(last, word, step, s1, s2, sums, count);
  }
};
using NoKernelSet = vlp::demod::KernelSet<NoMixKernel, NoResonateRotateKernel, vlp::demod::PortableFrontEnd>;

// Seconds for the iq and goertzel receivers of kernel set K over all frames.
template <class K>
std::pair<double, double> TimeBanks(const vlp::ReceiverConfig& rc, const std::vector<vlp::AdcFrame>& frames,
                                    int64_t& sink) {
  const double t_iq = Seconds([&] {
    auto r = std::make_unique<vlp::Receiver<vlp::demod::IqBankFor<K>>>(rc);
    r->Process(frames.data(), frames.size(), [&](const vlp::Measurement& m) { sink += m.emitter[0].x_nm; });
  });
  const double t_g = Seconds([&] {
    auto r = std::make_unique<vlp::Receiver<vlp::demod::GoertzelBankFor<K>>>(rc);
    r->Process(frames.data(), frames.size(), [&](const vlp::Measurement& m) { sink += m.emitter[0].x_nm; });
  });
  return {t_iq, t_g};
}

// The K = 1 IQ bank's per-chunk work, piece by piece, over the same frames
// in 256-frame chunks: the deinterleave copy into samples_[4][256] (as in
// iq_demodulator_bank.h), the channel statistics (portable, as the bank
// calls them, and vlp/kernels' AVX2 version), and the mix kernel alone
// on already deinterleaved samples. Prints seconds per pass.
template <class MixKernel>
double TimeMixKernelAlone(const std::vector<vlp::AdcFrame>& frames, const int16_t* ref_cos, const int16_t* ref_sin,
                          int64_t& sink) {
  static int16_t samples[vlp::kChannels][256];
  for (size_t u = 0; u < 256; ++u)
    for (size_t c = 0; c < vlp::kChannels; ++c) samples[c][u] = frames[u].ch[c];
  return Seconds([&] {
    for (size_t t = 0; t + 256 <= frames.size(); t += 256) {
      asm volatile("" : : : "memory");  // the samples may have changed: no hoisting
      for (size_t c = 0; c < vlp::kChannels; ++c) {
        const vlp::demod::DotPair d = MixKernel::Mix(samples[c], ref_cos, ref_sin, 256);
        sink += d.with_cos ^ d.with_sin;
      }
    }
  });
}

void PrintIqBreakdown(const std::vector<vlp::AdcFrame>& frames, const vlp::ReceiverConfig& rc, int64_t& sink) {
  int16_t ref_cos[256], ref_sin[256];
  vlp::nco::Nco nco(rc.bank.emitter[0].frequency_word);
  for (size_t u = 0; u < 256; ++u) {
    const vlp::nco::CosSin cs = nco.Next();
    ref_cos[u] = vlp::nco::RoundQ30ToQ15(cs.cos);
    ref_sin[u] = vlp::nco::RoundQ30ToQ15(cs.sin);
  }
  static int16_t samples[vlp::kChannels][256];
  const double copy = Seconds([&] {
    for (size_t t = 0; t + 256 <= frames.size(); t += 256) {
      for (uint32_t u = 0; u < 256; ++u)
        for (size_t c = 0; c < vlp::kChannels; ++c) samples[c][u] = frames[t + u].ch[c];
      asm volatile("" : : : "memory");  // every chunk's stores happen
      sink += samples[1][7];
    }
  });
  const double stats = Seconds([&] {
    vlp::demod::ChannelStats st[vlp::kChannels];
    for (size_t t = 0; t + 256 <= frames.size(); t += 256)
      sink += vlp::demod::AccumulateChannelStats(frames.data() + t, 256, -32768, 32767, st);
    sink += st[0].sum;
  });
  const double stats_avx2 = !vlp::kernels::CpuHasAvx2() ? 0 : Seconds([&] {
    vlp::demod::ChannelStats st[vlp::kChannels];
    for (size_t t = 0; t + 256 <= frames.size(); t += 256)
      sink += vlp::kernels::Avx2AccumulateChannelStats(frames.data() + t, 256, -32768, 32767, st);
    sink += st[0].sum;
  });
  const double mix_portable = TimeMixKernelAlone<vlp::demod::PortableMixKernel>(frames, ref_cos, ref_sin, sink);
  std::printf("part copy iq 1 %.4g\n", copy);
  std::printf("part stats iq 1 %.4g\n", stats);
  if (stats_avx2 > 0) std::printf("part stats-avx2 iq 1 %.4g\n", stats_avx2);
  std::printf("part mix-portable iq 1 %.4g\n", mix_portable);
  if (vlp::kernels::CpuHasAvx2())
    std::printf("part mix-avx2 iq 1 %.4g\n",
                TimeMixKernelAlone<vlp::kernels::Avx2MixKernel>(frames, ref_cos, ref_sin, sink));
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("kernel set %s 0 0\n", vlp::kernels::KernelSetName(vlp::kernels::KernelSetFromEnvironment()));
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
    // What replay runs (VLP_KERNEL, else the best this CPU has), and portable.
    const auto [t_iq, t_g] = vlp::kernels::WithKernelSet(vlp::kernels::KernelSetFromEnvironment(), [&](auto k) {
      return TimeBanks<decltype(k)>(rc, frames, sink);
    });
    const auto [t_iq_portable, t_g_portable] = TimeBanks<vlp::kernels::PortableKernelSet>(rc, frames, sink);
    const auto [t_iq_none, t_g_none] = TimeBanks<NoKernelSet>(rc, frames, sink);
    const double t_fft = Seconds([&] {
      vlp::dsp::FftBank b(hc);
      b.Process(frames.data(), frames.size(), [&](const vlp::dsp::HostWindow& w) { sink += w.window_index; });
    });
    std::printf("cpp bank iq %zu %.4g\n", k, work / t_iq);
    std::printf("cpp bank goertzel %zu %.4g\n", k, work / t_g);
    std::printf("cpp bank fft %zu %.4g\n", k, work / t_fft);
    std::printf("cpp portable iq %zu %.4g\n", k, work / t_iq_portable);
    std::printf("cpp portable goertzel %zu %.4g\n", k, work / t_g_portable);
    std::printf("cpp nokernel iq %zu %.4g\n", k, work / t_iq_none);
    std::printf("cpp nokernel goertzel %zu %.4g\n", k, work / t_g_none);
    if (k == 1) PrintIqBreakdown(frames, rc, sink);
    for (const char* method : {"iq", "goertzel", "fft"}) {
      const std::string cfg = dir + "/bench_replay_" + method + ".toml";
      {
        vlp::config::ReceiverParams p;
        p.sample_rate_hz = static_cast<uint32_t>(kFs);
        p.window_samples = kWindow;
        p.method = method == std::string("iq") ? vlp::config::Method::kIq
                   : method == std::string("goertzel") ? vlp::config::Method::kGoertzel
                                                       : vlp::config::Method::kFft;
        for (size_t i = 0; i < k; ++i)
          p.emitter[p.num_emitters++] = {static_cast<uint16_t>(i + 1), static_cast<uint32_t>(std::lround(freqs[i] * 1000))};
        std::ofstream c(cfg);
        c << vlp::config::ReceiverTomlText(p);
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
