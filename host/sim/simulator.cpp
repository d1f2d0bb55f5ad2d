#include "vlp/sim/simulator.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <utility>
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

namespace {

// Each occlusion of emitter `id` that blocks samples of window w: the
// window's per-sample mask (1 = line of sight blocked); empty if none does.
std::vector<uint8_t> OcclusionMask(const Scenario& s, int id, size_t w, const geometry::Pose<double>& pose) {
  std::vector<uint8_t> mask;
  const size_t n = s.window_samples;
  const uint64_t first = static_cast<uint64_t>(w) * n;
  for (const Occlusion& o : s.occlusions) {
    if (o.emitter != id) continue;
    if (o.kind == Occlusion::Kind::kRegion) {
      if (pose.x_mm >= o.x_min_mm && pose.x_mm <= o.x_max_mm && pose.y_mm >= o.y_min_mm && pose.y_mm <= o.y_max_mm)
        mask.assign(n, 1);
      continue;
    }
    const double window_start = static_cast<double>(first) / s.sample_rate_hz;
    const double window_end = static_cast<double>(first + n) / s.sample_rate_hz;
    if (o.to_s <= window_start || o.from_s >= window_end) continue;
    if (mask.empty()) mask.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(first + i) / s.sample_rate_hz;
      if (t >= o.from_s && t < o.to_s) mask[i] = 1;
    }
  }
  return mask;
}

// The photocurrent (uA) of a spot on each anode.
void AddSpot(const Receiver& rx, const Spot& spot, std::array<double, 4>* weight, double* ua, double* ua_x,
             double* ua_y) {
  double share[4];
  PinCushionSplit(spot.x_mm, spot.y_mm, rx.psd_length_x_mm, rx.psd_length_y_mm, share);
  const double current = spot.power_w * rx.responsivity_a_per_w * 1e6;
  for (int c = 0; c < 4; ++c) (*weight)[c] += current * share[c];
  *ua += current;
  *ua_x += current * spot.x_mm;
  *ua_y += current * spot.y_mm;
}

}  // namespace

std::string FaultNames(unsigned faults) {
  static const std::pair<unsigned, const char*> kNames[] = {
      {kFaultDark, "dark"}, {kFaultOccluded, "occluded"}, {kFaultReflection, "reflection"},
      {kFaultDrift, "drift"}, {kFaultClipping, "clipping"}};
  std::string out;
  for (const auto& [bit, name] : kNames)
    if (faults & bit) out += (out.empty() ? "" : "+") + std::string(name);
  return out.empty() ? "none" : out;
}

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
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<double> chan[4];
  for (auto& c : chan) c.resize(n);
  std::vector<double> gauss(n);
  std::vector<int16_t> out(4 * n);
  // uA per unit intensity on each anode: line of sight open, and blocked (the wall's light alone).
  std::vector<std::array<double, 4>> weight_open(ne), weight_blocked(ne);
  std::vector<std::vector<uint8_t>> blocked(ne);
  SimulationSummary summary;
  bool first = true;
  for (size_t w = 0; w < poses.size(); ++w) {
    const auto& pose = poses[w];
    const uint64_t first_index = static_cast<uint64_t>(w) * n;
    const bool burst = s.clipping && s.clipping->InWindow(static_cast<long>(w));
    const size_t truth_begin = truth ? truth->size() : 0;
    for (size_t j = 0; j < ne; ++j) {
      const Emitter& e = s.emitters[j];
      std::array<double, 4> direct{0, 0, 0, 0}, reflected{0, 0, 0, 0};
      double direct_ua = 0, direct_x = 0, direct_y = 0, wall_ua = 0, wall_x = 0, wall_y = 0;
      if (const auto spot = DirectSpot(e, rx, pose)) AddSpot(rx, *spot, &direct, &direct_ua, &direct_x, &direct_y);
      for (const Spot& spot : WallSpots(e, rx, pose, s.wall)) AddSpot(rx, spot, &reflected, &wall_ua, &wall_x, &wall_y);
      for (int c = 0; c < 4; ++c) {
        weight_open[j][c] = direct[c] + reflected[c];
        weight_blocked[j][c] = reflected[c];
      }
      blocked[j] = OcclusionMask(s, e.id, w, pose);
      if (truth) {
        const LosGeometry los = LineOfSight(e, rx, pose);
        TruthRow row;
        row.window = static_cast<long>(w);
        row.t_s = static_cast<double>(first_index) / s.sample_rate_hz;
        row.emitter = e.id;
        row.true_x_mm = los.visible ? los.x_mm : nan;
        row.true_y_mm = los.visible ? los.y_mm : nan;
        row.incidence_deg = los.incidence_deg;
        row.irradiance_deg = los.irradiance_deg;
        row.pose = pose;
        size_t open = n;
        for (uint8_t b : blocked[j]) open -= b;
        row.los_fraction = static_cast<double>(open) / static_cast<double>(n);
        const double direct_share = row.los_fraction;
        row.received_ua = direct_share * direct_ua + wall_ua;
        if (row.received_ua > 0.0) {
          row.centroid_x_mm = (direct_share * direct_x + wall_x) / row.received_ua;
          row.centroid_y_mm = (direct_share * direct_y + wall_y) / row.received_ua;
          row.reflected_fraction = wall_ua / row.received_ua;
        } else {
          row.centroid_x_mm = row.centroid_y_mm = row.reflected_fraction = nan;
        }
        row.frequency_hz = waves[j].FrequencyHz((static_cast<double>(first_index) + 0.5 * static_cast<double>(n)) /
                                                s.sample_rate_hz);
        row.faults = (e.dark ? kFaultDark : 0u) | (open < n ? kFaultOccluded : 0u) |
                     (wall_ua > 0.0 ? kFaultReflection : 0u) | (e.drift_hz_per_s != 0.0 ? kFaultDrift : 0u) |
                     (burst ? kFaultClipping : 0u);
        truth->push_back(row);
      }
    }
    // Noiseless photocurrents through the PSD response.
    for (size_t i = 0; i < n; ++i) {
      const uint64_t index = first_index + i;
      const double t = static_cast<double>(index) / s.sample_rate_hz;
      double x[4] = {0, 0, 0, 0};
      for (size_t j = 0; j < ne; ++j) {
        const auto& weight = !blocked[j].empty() && blocked[j][i] ? weight_blocked[j] : weight_open[j];
        if (weight[0] == 0.0 && weight[1] == 0.0 && weight[2] == 0.0 && weight[3] == 0.0) continue;  // no light
        const double intensity = 1.0 + s.emitters[j].modulation_depth * waves[j].Value(t, index);
        for (int c = 0; c < 4; ++c) x[c] += weight[c] * intensity;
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
    const uint64_t clipped_before = adc.clipped();
    // A clipping burst drives the four anodes past one rail of the converter.
    const double rail_input = burst && s.clipping->high_rail ? 2.0 * rx.adc_full_scale_ua : -rx.adc_full_scale_ua;
    const size_t burst_begin = burst ? s.clipping->offset_samples : n;
    const size_t burst_end = burst ? burst_begin + s.clipping->samples : n;
    for (int c = 0; c < 4; ++c) {
      if (sigma > 0.0) noise[c].Fill(first_index, gauss.data(), n);
      for (size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(first_index + i) / s.sample_rate_hz;
        // Ambient light covers the whole PSD (equal shares) and is far below
        // the PSD bandwidth, so it bypasses the first-order response.
        const double ambient = rx.ambient_dc_ua / 4.0 * (1.0 + rx.flicker_depth * std::sin(2.0 * M_PI * rx.flicker_hz * t));
        const double v = chan[c][i] + ambient + (sigma > 0.0 ? sigma * gauss[i] : 0.0);
        out[4 * i + static_cast<size_t>(c)] = adc.Convert(i >= burst_begin && i < burst_end ? rail_input : v);
      }
    }
    if (truth) {
      for (size_t r = truth_begin; r < truth->size(); ++r) (*truth)[r].clipped_samples = adc.clipped() - clipped_before;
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
       "rx_yaw_deg,rx_roll_deg,rx_pitch_deg,los_fraction,received_ua,centroid_x_mm,centroid_y_mm,"
       "reflected_fraction,frequency_hz,clipped_samples,fault\n";
  const double deg = geometry::kDegreesPerRadian;
  const auto z = NoNegativeZero;
  for (const auto& r : rows) {
    f << r.window << ',' << z(r.t_s) << ',' << r.emitter << ',' << z(r.true_x_mm) << ',' << z(r.true_y_mm) << ','
      << z(r.incidence_deg) << ',' << z(r.irradiance_deg) << ',' << z(r.pose.x_mm) << ',' << z(r.pose.y_mm) << ','
      << z(r.pose.z_mm) << ',' << z(r.pose.yaw_rad * deg) << ',' << z(r.pose.roll_rad * deg) << ','
      << z(r.pose.pitch_rad * deg) << ',' << z(r.los_fraction) << ',' << z(r.received_ua) << ','
      << z(r.centroid_x_mm) << ',' << z(r.centroid_y_mm) << ',' << z(r.reflected_fraction) << ','
      << std::setprecision(15) << z(r.frequency_hz) << std::setprecision(10) << ',' << r.clipped_samples << ','
      << FaultNames(r.faults) << '\n';
  }
}

void WriteReceiverToml(std::ostream& f, const Scenario& s) { f << config::ReceiverTomlText(ReceiverParamsOf(s)); }

}  // namespace vlp::sim
