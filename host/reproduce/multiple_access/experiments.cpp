#include "experiments.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

#include "private_demodulators.h"
#include "vlp/cdma/bpsk.h"
#include "vlp/cdma/correlator.h"
#include "vlp/cdma/kasami.h"
#include "vlp/cdma/pic.h"
#include "vlp/common/progress.h"
#include "vlp/sim/channel.h"
#include "vlp/sim/first_order_filter.h"
#include "vlp/sim/gaussian_noise.h"
#include "vlp/sim/noise_level.h"
#include "vlp/sim/pin_cushion.h"

namespace vlp::reproduce::multiple_access {
namespace {

constexpr double kFs = 1e6;
constexpr double kPsd = 9.0;  // 9 x 9 mm PSD, 8 mm lens (paper, Section 5.1)

// body(0 .. count-1) on `threads` workers; this thread draws the progress of `label`.
void ParallelFor(const char* label, size_t count, int threads, const std::function<void(size_t)>& body) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t n = std::min<size_t>(count, threads > 0 ? static_cast<size_t>(threads) : hw);
  std::atomic<size_t> next{0}, done{0};
  std::vector<std::thread> pool;
  for (size_t t = 0; t < n; ++t)
    pool.emplace_back([&] {
      for (size_t i = next++; i < count; i = next++) {
        body(i);
        ++done;
      }
    });
  Progress progress(label, count, "jobs");
  if (progress.enabled()) {
    while (done < count) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      progress.Update(done);
    }
  }
  for (auto& th : pool) th.join();
  progress.Update(done);
}

ErrorStats Stats(const std::vector<double>& e) {
  ErrorStats s;
  if (e.empty()) return s;
  for (double v : e) {
    s.mean += v;
    s.max = std::max(s.max, v);
  }
  s.mean /= static_cast<double>(e.size());
  for (double v : e) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(e.size() > 1 ? e.size() - 1 : 1));
  return s;
}

double Uniform01(uint64_t key) { return (static_cast<double>(sim::Mix64(key) >> 11) + 0.5) / 9007199254740992.0; }

sim::Receiver PaperReceiver() {
  sim::Receiver rx;
  rx.intrinsics = {8.0, 0.0, 0.0, 0.0, 0.0};
  rx.psd_length_x_mm = kPsd;
  rx.psd_length_y_mm = kPsd;
  return rx;
}

// Impact point of an emitter for a level receiver at the origin (via vlp_geometry).
sim::LosGeometry Los(double ex, double ey, double ez, double rx_x, double rx_y) {
  sim::Emitter e;
  e.position_mm = {ex, ey, ez};
  return sim::LineOfSight(e, PaperReceiver(), {rx_x, rx_y, 0.0, 0.0, 0.0, 0.0});
}

}  // namespace

std::vector<Placement> TenPositions() {
  // A triangular grid over one octant of the PSD (0 <= y <= x): by symmetry it
  // covers the whole surface (Fig. 12). Receiver steps of 450 mm on the floor
  // move the spot by 1.2 mm (f = 8 mm, H = 3 m).
  std::vector<Placement> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j <= i; ++j) {
      const double rx = 450.0 * i, ry = 450.0 * j;
      const auto los = Los(0, 0, 3000, rx, ry);
      out.push_back({rx, ry, los.x_mm, los.y_mm});
    }
  return out;
}

NoiseExperimentResult RunNoiseExperiment(const NoiseExperimentConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto positions = TenPositions();
  const size_t n = ((1u << cfg.bits) - 1) * 20;  // 20 samples per chip / per period at 50 kHz
  const double f = 50e3;
  const auto code = cdma::KasamiSmallSet(cfg.bits)[1];
  std::vector<double> sin_t(n), cos_t(n);
  for (size_t k = 0; k < n; ++k) {
    sin_t[k] = std::sin(2 * M_PI * f * k / kFs);
    cos_t[k] = std::cos(2 * M_PI * f * k / kFs);
  }
  const std::vector<double> bpsk = cdma::BpskWaveform(code, f, kFs, n);
  NoiseExperimentResult res;
  res.cells.assign(positions.size(), std::vector<ErrorStats>(cfg.snr_dbhz.size()));
  std::mutex points_mutex;
  const size_t cells = positions.size() * cfg.snr_dbhz.size();
  ParallelFor("reproduce: noise table", cells, cfg.threads, [&](size_t cell) {
    const size_t p = cell / cfg.snr_dbhz.size(), s = cell % cfg.snr_dbhz.size();
    thread_local std::unique_ptr<cdma::CdmaReceiver> cdma_rx;
    thread_local std::unique_ptr<cdma::FftCorrelator> fft;
    thread_local size_t made_for = 0;
    if (made_for != n + static_cast<size_t>(cfg.technique) * 1000003u) {
      cdma_rx = std::make_unique<cdma::CdmaReceiver>(std::vector<std::vector<double>>{bpsk});
      fft = std::make_unique<cdma::FftCorrelator>(n);
      made_for = n + static_cast<size_t>(cfg.technique) * 1000003u;
    }
    double share[4];
    sim::PinCushionSplit(positions[p].psd_x_mm, positions[p].psd_y_mm, kPsd, kPsd, share);
    std::vector<std::vector<double>> ch(4, std::vector<double>(n));
    std::vector<double> w(n), g(n);
    std::vector<double> errors;
    std::vector<ImpactSample> kept;
    for (int trial = 0; trial < cfg.trials; ++trial) {
      const uint64_t key = sim::Mix64(cfg.seed ^ sim::Mix64((cell << 20) + static_cast<uint64_t>(trial)));
      // Unsynchronised emitter: random carrier phase / code delay per trial.
      if (cfg.technique == Technique::kCdma) {
        const size_t d = static_cast<size_t>(Uniform01(key) * n) % n;
        for (size_t k = 0; k < n; ++k) w[(k + d) % n] = bpsk[k];
      } else {
        const double phi = 2 * M_PI * Uniform01(key);
        for (size_t k = 0; k < n; ++k) w[k] = std::sin(2 * M_PI * f * k / kFs + phi);
      }
      for (int c = 0; c < 4; ++c)
        for (size_t k = 0; k < n; ++k) ch[c][k] = share[c] * w[k];
      const double* ptr[4] = {ch[0].data(), ch[1].data(), ch[2].data(), ch[3].data()};
      const double sigma = sim::NoiseSigmaPerChannelDbHz(sim::TotalSignalPower(ptr, n), cfg.snr_dbhz[s], kFs / 2);
      for (int c = 0; c < 4; ++c) {
        sim::CounterGaussian(key, static_cast<uint64_t>(c)).Fill(0, g.data(), n);
        for (size_t k = 0; k < n; ++k) ch[c][k] += sigma * g[k];
      }
      double amp[4] = {};  // every technique sets all four; GCC cannot see the switch is exhaustive
      switch (cfg.technique) {
        case Technique::kIq:
          for (int c = 0; c < 4; ++c) amp[c] = PrivateIqAmplitude(ch[c].data(), sin_t, cos_t, n);
          break;
        case Technique::kFft: {
          const size_t bin = static_cast<size_t>(std::lround(f * n / kFs));
          for (int c = 0; c < 4; ++c) amp[c] = std::abs(fft->Spectrum(ch[c].data())[bin]);
          break;
        }
        case Technique::kBpf:
          for (int c = 0; c < 4; ++c) {
            auto s1 = PrivateBiquad::BandPass(f, cfg.bpf_bandwidth_hz, kFs), s2 = s1;
            double sum2 = 0.0;
            for (size_t k = 0; k < n; ++k) {
              const double y = s2.Step(s1.Step(ch[c][k]));
              sum2 += y * y;
            }
            amp[c] = std::sqrt(sum2 / n);  // RMS
          }
          break;
        case Technique::kCdma: {
          const auto est = cdma_rx->Despread(ch);
          for (int c = 0; c < 4; ++c) amp[c] = est[0].amplitude[c];
          break;
        }
      }
      double x, y;
      sim::ImpactFromCurrents(amp, kPsd, kPsd, &x, &y);
      errors.push_back(std::hypot(x - positions[p].psd_x_mm, y - positions[p].psd_y_mm));
      if (trial < cfg.keep_points)
        kept.push_back({static_cast<int>(p) + 1, cfg.snr_dbhz[s], positions[p].psd_x_mm, positions[p].psd_y_mm, x, y});
    }
    res.cells[p][s] = Stats(errors);
    if (!kept.empty()) {
      std::lock_guard<std::mutex> lock(points_mutex);
      res.points.insert(res.points.end(), kept.begin(), kept.end());
    }
  });
  std::sort(res.points.begin(), res.points.end(), [](const ImpactSample& a, const ImpactSample& b) {
    return a.position != b.position ? a.position < b.position : a.snr < b.snr;
  });
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

namespace {
// Three emitters 90 cm apart on the 3 m ceiling (Fig. 24 / Section 5.1).
const double kThree[3][2] = {{-450.0, 0.0}, {450.0, 0.0}, {0.0, 780.0}};
const double kThreeFreq[3] = {50e3, 70e3, 90e3};

// IQ with a low-pass of the given cut-off per emitter and channel; the
// amplitude of each sample is averaged over the last `window` samples.
struct StreamingIq {
  PrivateBiquad li, lq;
};
}  // namespace

WindowExperimentResult RunWindowExperiment(const WindowExperimentConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  const int max_window = *std::max_element(cfg.windows.begin(), cfg.windows.end());
  const size_t preroll = 5000;  // the filters run continuously; windows start after they settle
  const size_t total = preroll + static_cast<size_t>(max_window);
  double shares[3][4], gains[3], tx[3], ty[3];
  for (int e = 0; e < 3; ++e) {
    const auto los = Los(kThree[e][0], kThree[e][1], 3000, 0, 0);
    sim::PinCushionSplit(los.x_mm, los.y_mm, kPsd, kPsd, shares[e]);
    gains[e] = los.gain;
    tx[e] = los.x_mm;
    ty[e] = los.y_mm;
  }
  const double g0 = gains[0];
  for (double& g : gains) g /= g0;
  WindowExperimentResult res;
  res.cells.assign(cfg.windows.size(), std::vector<ErrorStats>(cfg.snr_db.size()));
  std::vector<std::vector<std::vector<double>>> errors(cfg.snr_db.size(),
                                                       std::vector<std::vector<double>>(cfg.windows.size()));
  ParallelFor("reproduce: table 4", cfg.snr_db.size() * static_cast<size_t>(cfg.trials), cfg.threads, [&](size_t job) {
    const size_t s = job / cfg.trials;
    const uint64_t key = sim::Mix64(cfg.seed ^ sim::Mix64(0x7AB1E4ull + (job << 8)));
    std::vector<std::vector<double>> ch(4, std::vector<double>(total, 0.0));
    double phase[3];
    for (int e = 0; e < 3; ++e) phase[e] = 2 * M_PI * Uniform01(key + 17 * (e + 1));
    for (size_t k = 0; k < total; ++k)
      for (int e = 0; e < 3; ++e) {
        const double w = gains[e] * std::sin(2 * M_PI * kThreeFreq[e] * k / kFs + phase[e]);
        for (int c = 0; c < 4; ++c) ch[c][k] += shares[e][c] * w;
      }
    const double* ptr[4] = {ch[0].data(), ch[1].data(), ch[2].data(), ch[3].data()};
    const double ps = sim::TotalSignalPower(ptr, total);
    const double sigma = cfg.snr_band_hz > 0
                             ? sim::NoiseSigmaPerChannelDbHz(ps, cfg.snr_db[s] + 10 * std::log10(cfg.snr_band_hz), kFs / 2)
                             : sim::NoiseSigmaPerChannelDb(ps, cfg.snr_db[s]);
    std::vector<double> g(total);
    for (int c = 0; c < 4; ++c) {
      sim::CounterGaussian(key, static_cast<uint64_t>(c)).Fill(0, g.data(), total);
      for (size_t k = 0; k < total; ++k) ch[c][k] += sigma * g[k];
    }
    // Per emitter and channel: prefix sums of the instantaneous IQ magnitude.
    std::vector<double> prefix(total + 1);
    std::vector<std::vector<std::array<double, 4>>> amp(3, std::vector<std::array<double, 4>>(cfg.windows.size()));
    for (int e = 0; e < 3; ++e)
      for (int c = 0; c < 4; ++c) {
        // two cascaded Butterworth sections: low-pass at half the band-pass width
        auto i1 = PrivateBiquad::LowPass(cfg.lpf_bandwidth_hz / 2, kFs), i2 = i1, q1 = i1, q2 = i1;
        prefix[0] = 0.0;
        for (size_t k = 0; k < total; ++k) {
          const double a = 2 * M_PI * kThreeFreq[e] * k / kFs;
          const double i = i2.Step(i1.Step(2 * ch[c][k] * std::sin(a)));
          const double q = q2.Step(q1.Step(2 * ch[c][k] * std::cos(a)));
          prefix[k + 1] = prefix[k] + std::hypot(i, q);
        }
        for (size_t wi = 0; wi < cfg.windows.size(); ++wi) {
          const size_t w = static_cast<size_t>(cfg.windows[wi]);
          amp[e][wi][c] = (prefix[preroll + w] - prefix[preroll]) / static_cast<double>(w);
        }
      }
    std::vector<double> mean_err(cfg.windows.size());
    for (size_t wi = 0; wi < cfg.windows.size(); ++wi) {
      double sum = 0.0;
      for (int e = 0; e < 3; ++e) {
        double x, y;
        sim::ImpactFromCurrents(amp[e][wi].data(), kPsd, kPsd, &x, &y);
        sum += std::hypot(x - tx[e], y - ty[e]);
      }
      mean_err[wi] = sum / 3.0;  // "mean error of the three emitters"
    }
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    for (size_t wi = 0; wi < cfg.windows.size(); ++wi) errors[s][wi].push_back(mean_err[wi]);
  });
  for (size_t s = 0; s < cfg.snr_db.size(); ++s)
    for (size_t wi = 0; wi < cfg.windows.size(); ++wi) res.cells[wi][s] = Stats(errors[s][wi]);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

namespace {

// One noiseless CDMA scene: codes 1..k of the set, all starting together
// ("zero offset"), each arriving with a random sub-sample delay through the
// PSD's 200 kHz first-order response; PIC subtracts references made with the
// same channel model at the integer delay found by the correlation.
void MaiScene(int bits, const std::vector<std::array<double, 2>>& xy, uint64_t key, int pic_iterations,
              std::vector<MaiPoint>* points, int scenario_id) {
  const auto set = cdma::KasamiSmallSet(bits);
  const size_t n = ((1u << bits) - 1) * 20;
  const double f = 50e3;
  std::vector<std::vector<double>> refs;
  std::vector<std::vector<double>> ch(4, std::vector<double>(n, 0.0));
  std::vector<double> tx, ty;
  for (size_t j = 0; j < xy.size(); ++j) {
    const auto los = Los(xy[j][0], xy[j][1], 3000, 0, 0);
    tx.push_back(los.x_mm);
    ty.push_back(los.y_mm);
    double share[4];
    sim::PinCushionSplit(los.x_mm, los.y_mm, kPsd, kPsd, share);
    const double frac = Uniform01(key + 31 * (j + 1)) / kFs;
    // Two code periods through the PSD response; keep the second (steady state, periodic).
    auto make = [&](double delay) {
      sim::FirstOrderLowPass lp(200e3, kFs);
      std::vector<double> two = cdma::BpskWaveform(set[j + 1], f, kFs, 2 * n, delay);
      std::vector<double> out(n);
      for (size_t k = 0; k < 2 * n; ++k) {
        const double y = lp.Step(two[k]);
        if (k >= n) out[k - n] = y;
      }
      return out;
    };
    const auto arriving = make(frac);
    refs.push_back(make(0.0));
    for (int c = 0; c < 4; ++c)
      for (size_t k = 0; k < n; ++k) ch[c][k] += share[c] * los.gain / 1e-6 * arriving[k];
  }
  cdma::CdmaReceiver rx(refs);
  const auto plain = rx.Despread(ch);
  const auto pic = rx.DespreadWithPic(ch, pic_iterations);
  for (size_t j = 0; j < xy.size(); ++j) {
    MaiPoint p{scenario_id, static_cast<int>(j) + 1, tx[j], ty[j], 0, 0, 0, 0};
    sim::ImpactFromCurrents(plain[j].amplitude.data(), kPsd, kPsd, &p.x_no_pic, &p.y_no_pic);
    sim::ImpactFromCurrents(pic[j].amplitude.data(), kPsd, kPsd, &p.x_pic, &p.y_pic);
    points->push_back(p);
  }
}

MaiRow Summarise(int emitters, const std::vector<MaiPoint>& pts) {
  MaiRow r;
  r.emitters = emitters;
  for (const auto& p : pts) {
    const double a = 1e3 * std::hypot(p.x_no_pic - p.true_x, p.y_no_pic - p.true_y);
    const double b = 1e3 * std::hypot(p.x_pic - p.true_x, p.y_pic - p.true_y);
    r.bias_no_pic_um_mean += a;
    r.bias_pic_um_mean += b;
    r.bias_no_pic_um_max = std::max(r.bias_no_pic_um_max, a);
    r.bias_pic_um_max = std::max(r.bias_pic_um_max, b);
  }
  r.bias_no_pic_um_mean /= static_cast<double>(pts.size());
  r.bias_pic_um_mean /= static_cast<double>(pts.size());
  return r;
}

}  // namespace

MaiResult RunMaiExperiment(int trials, int pic_iterations, unsigned long long seed, int threads) {
  MaiResult res;
  res.pic_iterations = pic_iterations;
  std::vector<std::vector<MaiPoint>> per(11);
  std::mutex m;
  ParallelFor("reproduce: MAI", 9 * static_cast<size_t>(trials), threads, [&](size_t job) {
    const int k = 2 + static_cast<int>(job / trials);
    const uint64_t key = sim::Mix64(seed ^ sim::Mix64(0x3A1ull + (job << 8)));
    // Random emitters within the FoV: spots within +/-3.6 mm of the centre.
    std::vector<std::array<double, 2>> xy;
    for (int j = 0; j < k; ++j)
      xy.push_back({(Uniform01(key + 2 * j) - 0.5) * 2700.0, (Uniform01(key + 2 * j + 1) - 0.5) * 2700.0});
    std::vector<MaiPoint> pts;
    MaiScene(10, xy, key, pic_iterations, &pts, k);
    std::lock_guard<std::mutex> lock(m);
    if (job % trials == 0) res.points.insert(res.points.end(), pts.begin(), pts.end());  // Fig. 17: first trial
    per[k].insert(per[k].end(), pts.begin(), pts.end());
  });
  for (int k = 2; k <= 10; ++k) res.rows.push_back(Summarise(k, per[k]));
  // Fig. 16: five emitters on a 90 cm pattern, 8 and 10 bits.
  const std::vector<std::array<double, 2>> five{{0, 0}, {900, 0}, {-900, 0}, {0, 900}, {0, -900}};
  for (int bits : {8, 10}) {
    std::vector<MaiPoint> pts;
    MaiScene(bits, five, sim::Mix64(seed + bits), pic_iterations, &pts, 100 + bits);
    res.fig16.push_back(Summarise(5, pts));
    res.fig16.back().emitters = bits;  // row keyed by code length
    res.points.insert(res.points.end(), pts.begin(), pts.end());
  }
  // FDMA, three emitters, no noise: the Table 4 receiver's bias (1 kHz IQ, 10000-sample window).
  WindowExperimentConfig w;
  w.windows = {10000};
  w.snr_db = {400.0};  // noise 40 orders of magnitude below the signal: effectively none
  w.trials = 4;
  w.threads = threads;
  w.seed = seed;
  const auto wr = RunWindowExperiment(w);
  res.fdma_three_emitter_bias_um = 1e3 * wr.cells[0][0].max;
  return res;
}

}  // namespace vlp::reproduce::multiple_access
