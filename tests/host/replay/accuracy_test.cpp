// Accuracy evidence (issue 3): on real-looking captures — ambient DC larger
// than the signals, 100 Hz flicker, emitter clocks tens of ppm off nominal,
// windows of 1 000 to 100 000 samples, SNR 40-80 dB — the impact-point error
// of each method stays within 1.1x of an optimal least-squares sinusoid fit
// on the same (quantised) samples.
//
// Two LS references, both joint fits per window and channel of a constant
// plus a cosine and sine per emitter, then the same coherent estimator and
// eqs. (1)-(2):
//   nominal — at the configured frequencies (what the receiver knows).
//   oracle  — at each emitter's TRUE frequency (clock offset included).
// With a rectangular window the tens-of-ppm offsets make the neighbours
// leak into every fixed-frequency projection (0.3 um floor; fft, which stays
// rectangular like the paper, sits there: asserted within 1.1x of the
// nominal fit). The fixed-point banks run with receiver.toml's default
// 10 % Tukey taper (include/vlp/demod/window_taper.h), which removes that
// leakage and the flicker's: iq and goertzel are asserted within 1.1x of the
// oracle fit everywhere (they beat it where its rectangular window leaks).
// Error = RMS over windows and emitters of the distance to the true impact
// point.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/nco/nco.h"
#include "vlp/receiver/receiver.h"
#include "vlp/reference/impact_reference.h"

namespace vlp {
namespace {

constexpr double kFs = 1e6;
constexpr double kHalfLengthMm = 4.5;

struct TrueEmitter {
  uint16_t id;
  double nominal_hz, ppm, amplitude, x_mm, y_mm;
};
const TrueEmitter kEmitters[] = {
    {1, 50000, +25, 5200, 1.20, -0.80},
    {2, 70000, -40, 4400, -2.50, 1.75},
    {3, 90000, +15, 3600, 0.30, 3.10},
};
constexpr size_t kK = 3;

// Anode shares (sum 1) of an impact point, X1 + X2 = Y1 + Y2 = 1/2.
Eigen::Vector4d Shares(double x_mm, double y_mm) {
  const double u = x_mm / kHalfLengthMm, v = y_mm / kHalfLengthMm;
  const double x2 = (1 + u + v) / 4, y1 = (1 + u - v) / 4;
  return {0.5 - x2, x2, y1, 0.5 - y1};
}

void ImpactFromCurrents(const double i[4], double* x, double* y) {
  const reference::ImpactMm p = reference::ImpactFromCurrents(i, 2 * kHalfLengthMm, 2 * kHalfLengthMm);
  *x = p.x_mm;
  *y = p.y_mm;
}

struct Errors {
  double sum_sq = 0;
  size_t count = 0;
  void Add(double x, double y, const TrueEmitter& e) {
    sum_sq += (x - e.x_mm) * (x - e.x_mm) + (y - e.y_mm) * (y - e.y_mm);
    ++count;
  }
  double Rms() const { return std::sqrt(sum_sq / count); }
};

struct Scenario {
  uint32_t window;
  double snr_db;
};

struct Result {
  double oracle, nominal, iq, goertzel, fft;
};

Result RunScenario(const Scenario& s) {
  const uint32_t n = s.window;
  const size_t windows = std::max<size_t>(3, 100000 / n);
  std::mt19937_64 rng(1234 + n + static_cast<int>(s.snr_db));
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0, 2 * M_PI);
  const Eigen::Vector4d ambient(9000, 6000, 7000, 5000);  // DC > every tone
  double phase[kK];
  Eigen::Vector4d share[kK];
  for (size_t k = 0; k < kK; ++k) {
    phase[k] = uniform(rng);
    share[k] = Shares(kEmitters[k].x_mm, kEmitters[k].y_mm);
  }
  // SNR of emitter 1 (mean channel tone power over the noise, BW fs/2).
  const double p1 = (kEmitters[0].amplitude * share[0]).squaredNorm() / 4 / 2;
  const double sigma = std::sqrt(p1 / std::pow(10, s.snr_db / 10));

  ReceiverConfig rc;
  rc.bank.window_samples = n;
  rc.bank.num_emitters = kK;
  rc.bank.taper_permille = 100;  // receiver.toml's default window_taper = 0.1
  dsp::HostBankConfig hc;
  hc.sample_rate_hz = kFs;
  hc.window_samples = n;
  for (size_t k = 0; k < kK; ++k) {
    rc.bank.emitter[k] = {kEmitters[k].id, nco::FrequencyWord(kEmitters[k].nominal_hz, kFs)};
    hc.emitters.push_back({kEmitters[k].id, kEmitters[k].nominal_hz});
  }
  EXPECT_EQ(demod::Validate(rc.bank), demod::ConfigStatus::kOk);
  auto iq = std::make_unique<Receiver<demod::IqDemodulatorBank>>(rc);
  auto goertzel = std::make_unique<Receiver<demod::GoertzelBank>>(rc);
  dsp::FftBank fft(hc);
  Errors e_ls, e_nominal, e_iq, e_goertzel, e_fft;
  auto fixed_sink = [](Errors* e) {
    return [e](const Measurement& m) {
      for (size_t k = 0; k < kK; ++k) e->Add(m.emitter[k].x_nm * 1e-6, m.emitter[k].y_nm * 1e-6, kEmitters[k]);
    };
  };
  std::vector<AdcFrame> frames(n);
  Eigen::MatrixXd a(n, 1 + 2 * kK), a_nominal(n, 1 + 2 * kK);
  Eigen::MatrixXd x(n, 4);
  for (size_t w = 0; w < windows; ++w) {
    for (uint32_t u = 0; u < n; ++u) {
      const double t = static_cast<double>(w) * n + u;
      const double flicker = 1 + 0.1 * std::sin(2 * M_PI * 100 * t / kFs + 0.7);
      Eigen::Vector4d v = ambient * flicker;
      a(u, 0) = 1;
      a_nominal(u, 0) = 1;
      for (size_t k = 0; k < kK; ++k) {
        const double f = kEmitters[k].nominal_hz * (1 + kEmitters[k].ppm * 1e-6);
        const double arg = 2 * M_PI * f * t / kFs;
        v += kEmitters[k].amplitude * share[k] * std::cos(arg + phase[k]);
        a(u, 1 + 2 * k) = std::cos(arg);
        a(u, 2 + 2 * k) = std::sin(arg);
        const double nominal = 2 * M_PI * kEmitters[k].nominal_hz * t / kFs;
        a_nominal(u, 1 + 2 * k) = std::cos(nominal);
        a_nominal(u, 2 + 2 * k) = std::sin(nominal);
      }
      for (size_t c = 0; c < 4; ++c) {
        const double q = std::round(v[c] + sigma * gauss(rng));
        frames[u].ch[c] = static_cast<int16_t>(std::clamp(q, -32768.0, 32767.0));
        x(u, c) = frames[u].ch[c];
      }
    }
    iq->Process(frames.data(), n, fixed_sink(&e_iq));
    goertzel->Process(frames.data(), n, fixed_sink(&e_goertzel));
    fft.Process(frames.data(), n, [&](const dsp::HostWindow& hw) {
      for (size_t k = 0; k < kK; ++k) {
        double px, py;
        ImpactFromCurrents(hw.emitter[k].current, &px, &py);
        e_fft.Add(px, py, kEmitters[k]);
      }
    });
    auto least_squares = [&](const Eigen::MatrixXd& design, Errors* e) {
      const Eigen::MatrixXd coef = (design.transpose() * design).ldlt().solve(design.transpose() * x);
      for (size_t k = 0; k < kK; ++k) {
        std::complex<double> z[4], total = 0;
        for (size_t c = 0; c < 4; ++c) {
          z[c] = {coef(1 + 2 * k, c), -coef(2 + 2 * k, c)};
          total += z[c];
        }
        double cur[4];
        for (size_t c = 0; c < 4; ++c) cur[c] = (z[c] * std::conj(total)).real();
        double px, py;
        ImpactFromCurrents(cur, &px, &py);
        e->Add(px, py, kEmitters[k]);
      }
    };
    least_squares(a, &e_ls);
    least_squares(a_nominal, &e_nominal);
  }
  return {e_ls.Rms(), e_nominal.Rms(), e_iq.Rms(), e_goertzel.Rms(), e_fft.Rms()};
}

TEST(ReplayAccuracy, WithinTenPercentOfTheLeastSquaresFit) {
  std::printf("%7s %4s %10s %10s %10s %10s %10s | vs nominal LS: iq goertzel fft | vs oracle LS: iq goertzel fft\n",
              "N", "SNR", "oracle um", "nominal um", "iq um", "goertz um", "fft um");
  for (uint32_t n : {1000u, 10000u, 100000u}) {
    for (double snr : {40.0, 60.0, 80.0}) {
      const Result r = RunScenario({n, snr});
      std::printf("%7u %4.0f %10.4f %10.4f %10.4f %10.4f %10.4f |   %.3f %.3f %.3f |   %.3f %.3f %.3f\n", n, snr,
                  r.oracle * 1e3, r.nominal * 1e3, r.iq * 1e3, r.goertzel * 1e3, r.fft * 1e3, r.iq / r.nominal,
                  r.goertzel / r.nominal, r.fft / r.nominal, r.iq / r.oracle, r.goertzel / r.oracle,
                  r.fft / r.oracle);
      EXPECT_LE(r.iq, 1.1 * r.oracle) << "iq, N " << n << ", SNR " << snr;
      EXPECT_LE(r.goertzel, 1.1 * r.oracle) << "goertzel, N " << n << ", SNR " << snr;
      EXPECT_LE(r.fft, 1.1 * r.nominal) << "fft, N " << n << ", SNR " << snr;
    }
  }
}

}  // namespace
}  // namespace vlp
