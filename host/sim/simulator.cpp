#include "vlp/sim/simulator.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "vlp/common/error.h"
#include "vlp/common/number_format.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/config/receiver_toml.h"
#include "vlp/sim/adc.h"
#include "vlp/sim/first_order_filter.h"
#include "vlp/sim/gaussian_noise.h"
#include "vlp/sim/noise_level.h"
#include "vlp/sim/pin_cushion.h"

namespace vlp::sim {

SimulationSummary Simulate(const Scenario& s,
                           const std::function<void(const int16_t*, size_t)>& sink,
                           std::vector<TruthRow>* truth) {
  const Receiver& rx = s.receiver;
  const auto poses = WindowPoses(s);
  const size_t n = s.window_samples;
  const size_t ne = s.emitters.size();
  std::vector<EmitterWaveform> waves;
  for (const auto& e : s.emitters) waves.emplace_back(e, s.seed);
  std::vector<FirstOrderLowPass> psd_filter(4, FirstOrderLowPass(rx.bandwidth_hz, s.sample_rate_hz));
  std::vector<CounterGaussian> noise;
  for (uint64_t c = 0; c < 4; ++c) noise.emplace_back(s.seed, Mix64(0x4E015Eull + c));
  Adc adc(rx.adc_bits, rx.adc_full_scale_ua);

  std::vector<double> chan[4];
  for (auto& c : chan) c.resize(n);
  std::vector<double> gauss(n);
  std::vector<int16_t> out(4 * n);
  std::vector<std::array<double, 4>> weight(ne);  // uA per unit intensity on each anode
  SimulationSummary summary;
  bool first = true;
  for (size_t w = 0; w < poses.size(); ++w) {
    const auto& pose = poses[w];
    const uint64_t first_index = static_cast<uint64_t>(w) * n;
    for (size_t j = 0; j < ne; ++j) {
      const Emitter& e = s.emitters[j];
      weight[j] = {0, 0, 0, 0};
      for (const Spot& spot : Spots(e, rx, pose, s.wall)) {
        double share[4];
        PinCushionSplit(spot.x_mm, spot.y_mm, rx.psd_length_x_mm, rx.psd_length_y_mm, share);
        const double ua = spot.power_w * rx.responsivity_a_per_w * 1e6;
        for (int c = 0; c < 4; ++c) weight[j][c] += ua * share[c];
      }
      if (truth) {
        const LosGeometry los = LineOfSight(e, rx, pose);
        TruthRow row;
        row.window = static_cast<long>(w);
        row.t_s = static_cast<double>(first_index) / s.sample_rate_hz;
        row.emitter = e.id;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        row.true_x_mm = los.visible ? los.x_mm : nan;
        row.true_y_mm = los.visible ? los.y_mm : nan;
        row.incidence_deg = los.incidence_deg;
        row.irradiance_deg = los.irradiance_deg;
        row.pose = pose;
        truth->push_back(row);
      }
    }
    // Noiseless photocurrents through the PSD response.
    for (size_t i = 0; i < n; ++i) {
      const uint64_t index = first_index + i;
      const double t = static_cast<double>(index) / s.sample_rate_hz;
      double x[4] = {0, 0, 0, 0};
      for (size_t j = 0; j < ne; ++j) {
        const double intensity = 1.0 + s.emitters[j].modulation_depth * waves[j].Value(t, index);
        for (int c = 0; c < 4; ++c) x[c] += weight[j][c] * intensity;
      }
      if (first) {  // start in steady state, not from a dark sensor
        for (int c = 0; c < 4; ++c) psd_filter[c].Reset(x[c]);
        first = false;
      }
      for (int c = 0; c < 4; ++c) chan[c][i] = psd_filter[c].Step(x[c]);
    }
    double sigma = 0.0;
    const double* ptr[4] = {chan[0].data(), chan[1].data(), chan[2].data(), chan[3].data()};
    switch (s.noise.kind) {
      case NoiseKind::kNone: break;
      case NoiseKind::kSnrDbHz:
        sigma = NoiseSigmaPerChannelDbHz(TotalSignalPower(ptr, n), s.noise.snr, s.noise.bandwidth_hz);
        break;
      case NoiseKind::kSnrDb: sigma = NoiseSigmaPerChannelDb(TotalSignalPower(ptr, n), s.noise.snr); break;
      case NoiseKind::kRms: sigma = s.noise.rms_ua; break;
    }
    for (int c = 0; c < 4; ++c) {
      if (sigma > 0.0) noise[c].Fill(first_index, gauss.data(), n);
      for (size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(first_index + i) / s.sample_rate_hz;
        // Ambient light covers the whole PSD (equal shares) and is far below
        // the PSD bandwidth, so it bypasses the first-order response.
        const double ambient = rx.ambient_dc_ua / 4.0 * (1.0 + rx.flicker_depth * std::sin(2.0 * M_PI * rx.flicker_hz * t));
        const double v = chan[c][i] + ambient + (sigma > 0.0 ? sigma * gauss[i] : 0.0);
        out[4 * i + static_cast<size_t>(c)] = adc.Convert(v);
      }
    }
    sink(out.data(), n);
    summary.frames += n;
  }
  summary.windows = static_cast<long>(poses.size());
  summary.clipped_samples = adc.clipped();
  return summary;
}

void WriteTruthCsv(std::ostream& f, const std::vector<TruthRow>& rows) {
  f.precision(10);
  f << "window,t_s,emitter,true_x_mm,true_y_mm,incidence_deg,irradiance_deg,rx_x_mm,rx_y_mm,rx_z_mm,"
       "rx_yaw_deg,rx_roll_deg,rx_pitch_deg\n";
  const double deg = geometry::kDegreesPerRadian;
  const auto z = NoNegativeZero;
  for (const auto& r : rows) {
    f << r.window << ',' << z(r.t_s) << ',' << r.emitter << ',' << z(r.true_x_mm) << ',' << z(r.true_y_mm) << ','
      << z(r.incidence_deg) << ',' << z(r.irradiance_deg) << ',' << z(r.pose.x_mm) << ',' << z(r.pose.y_mm) << ','
      << z(r.pose.z_mm) << ',' << z(r.pose.yaw_rad * deg) << ',' << z(r.pose.roll_rad * deg) << ','
      << z(r.pose.pitch_rad * deg) << '\n';
  }
}

void WriteReceiverToml(std::ostream& f, const Scenario& s) { f << config::ReceiverTomlText(ReceiverParamsOf(s)); }

}  // namespace vlp::sim
