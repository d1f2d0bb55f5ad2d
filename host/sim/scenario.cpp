#include "vlp/sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "vlp/common/error.h"
#include "vlp/common/number_format.h"
#include "vlp/common/toml_reader.h"
#include "vlp/config/receiver_toml.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/optics/wall_panel_toml.h"

namespace vlp::sim {
namespace {

using vlp::geometry::kRadiansPerDegree;

std::array<double, 3> Vec3(const TomlTable& t, const char* key) {
  const auto v = t.Numbers(key, 3);
  return {v[0], v[1], v[2]};
}

std::array<double, 3> Vec3Or(const TomlTable& t, const char* key, std::array<double, 3> fallback) {
  return t.Has(key) ? Vec3(t, key) : fallback;
}

double PositiveOr(const TomlTable& t, const char* key, double fallback) {
  const double v = t.OptionalNumber(key).value_or(fallback);
  if (!(v > 0.0)) t.Fail(key, "must be > 0");
  return v;
}

double Positive(const TomlTable& t, const char* key) {
  const double v = t.Number(key);
  if (!(v > 0.0)) t.Fail(key, "must be > 0");
  return v;
}

geometry::Pose<double> ReadPose(const TomlTable& t) {
  const auto p = Vec3(t, "position_mm");
  return {p[0], p[1], p[2], t.OptionalNumber("yaw_deg").value_or(0.0) * kRadiansPerDegree,
          t.OptionalNumber("roll_deg").value_or(0.0) * kRadiansPerDegree, t.OptionalNumber("pitch_deg").value_or(0.0) * kRadiansPerDegree};
}

double WindowS(const Scenario& s) { return static_cast<double>(s.window_samples) / s.sample_rate_hz; }

// A circle's given duration, or a line's length over the speed.
double PathDurationS(const Path& p) {
  if (p.kind == Path::Kind::kCircle) return p.duration_s;
  const double dx = p.to_mm[0] - p.from_mm[0], dy = p.to_mm[1] - p.from_mm[1], dz = p.to_mm[2] - p.from_mm[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz) / p.speed_mm_s;
}

}  // namespace

Scenario LoadScenario(const std::string& path) { return ReadScenario(TomlDocument::Load(path)); }

Scenario ReadScenario(const TomlDocument& doc) {
  const std::string& path = doc.name();
  const TomlTable top = doc.Root();
  Scenario s;
  s.file = path;
  s.sample_rate_hz = Positive(top, "sample_rate_hz");
  s.window_samples = static_cast<size_t>(top.Integer("window_samples", 1));
  s.seed = static_cast<uint64_t>(top.OptionalInteger("seed").value_or(1));
  s.method_given = top.Has("method");
  s.method = top.OptionalString("method").value_or("iq");

  Receiver& rx = s.receiver;
  if (const auto t = top.OptionalTable("psd")) {
    rx.psd_length_x_mm = PositiveOr(*t, "length_x_mm", rx.psd_length_x_mm);
    rx.psd_length_y_mm = PositiveOr(*t, "length_y_mm", rx.psd_length_y_mm);
    rx.bandwidth_hz = t->OptionalNumber("bandwidth_hz").value_or(rx.bandwidth_hz);
    rx.responsivity_a_per_w = t->OptionalNumber("responsivity_a_per_w").value_or(rx.responsivity_a_per_w);
    t->Finish();
  }
  if (const auto t = top.OptionalTable("lens")) {
    rx.intrinsics.f_mm = PositiveOr(*t, "focal_length_mm", rx.intrinsics.f_mm);
    rx.intrinsics.cx_mm = t->OptionalNumber("cx_mm").value_or(0.0);
    rx.intrinsics.cy_mm = t->OptionalNumber("cy_mm").value_or(0.0);
    rx.intrinsics.k1 = t->OptionalNumber("k1").value_or(0.0);
    rx.intrinsics.k2 = t->OptionalNumber("k2").value_or(0.0);
    rx.aperture_area_mm2 = t->OptionalNumber("aperture_area_mm2").value_or(rx.aperture_area_mm2);
    const auto m = Vec3Or(*t, "misalignment_deg", {0, 0, 0});
    rx.misalignment = {m[0] * kRadiansPerDegree, m[1] * kRadiansPerDegree, m[2] * kRadiansPerDegree};
    t->Finish();
  }
  if (const auto t = top.OptionalTable("adc")) {
    rx.adc_bits = static_cast<int>(t->OptionalInteger("bits", 1, 16).value_or(rx.adc_bits));
    rx.adc_full_scale_ua = PositiveOr(*t, "full_scale_ua", rx.adc_full_scale_ua);
    t->Finish();
  }
  if (const auto t = top.OptionalTable("ambient")) {
    rx.ambient_dc_ua = t->OptionalNumber("dc_ua").value_or(0.0);
    rx.flicker_depth = t->OptionalNumber("flicker_depth").value_or(0.0);
    rx.flicker_hz = t->OptionalNumber("flicker_hz").value_or(100.0);
    t->Finish();
  }
  if (const auto t = top.OptionalTable("noise")) {
    const int given = t->Has("snr_dbhz") + t->Has("snr_db") + t->Has("rms_ua");
    if (given > 1) t->FailTable("give only one of snr_dbhz, snr_db, rms_ua");
    if (t->Has("snr_dbhz")) {
      s.noise.kind = NoiseKind::kSnrDbHz;
      s.noise.snr = t->Number("snr_dbhz");
      s.noise.bandwidth_hz = t->OptionalNumber("bandwidth_hz").value_or(s.sample_rate_hz / 2.0);
    } else if (t->Has("snr_db")) {
      s.noise.kind = NoiseKind::kSnrDb;
      s.noise.snr = t->Number("snr_db");
    } else if (t->Has("rms_ua")) {
      s.noise.kind = NoiseKind::kRms;
      s.noise.rms_ua = t->Number("rms_ua");
    }
    if (t->Has("bandwidth_hz") && s.noise.kind != NoiseKind::kSnrDbHz)
      t->Fail("bandwidth_hz", "goes only with snr_dbhz");
    t->Finish();
  }
  if (const auto t = top.OptionalTable("wall")) s.wall = optics::ReadWallPanel(*t, optics::WallKeys::kTruth);
  const auto emitters = top.TableArray("emitter");
  if (emitters.empty()) top.Fail("emitter", "no [[emitter]] given");
  std::set<int> ids;
  for (const TomlTable& t : emitters) {
    Emitter e;
    e.id = static_cast<int>(t.Integer("id", INT32_MIN, INT32_MAX));
    if (!ids.insert(e.id).second) t.Fail("id", "duplicate emitter id " + std::to_string(e.id));
    e.position_mm = Vec3(t, "position_mm");
    e.normal = Vec3Or(t, "normal", e.normal);
    e.half_power_angle_deg = t.OptionalNumber("half_power_angle_deg").value_or(e.half_power_angle_deg);
    if (!(e.half_power_angle_deg > 0.0 && e.half_power_angle_deg < 90.0))
      t.Fail("half_power_angle_deg", "must be in (0, 90)");
    e.power_w = t.OptionalNumber("power_w").value_or(e.power_w);
    e.modulation_depth = t.OptionalNumber("modulation_depth").value_or(e.modulation_depth);
    e.modulation = t.OptionalChoice<Modulation>("modulation", {{"sine", Modulation::kSine}, {"kasami", Modulation::kKasami}})
                       .value_or(Modulation::kSine);
    e.frequency_hz = Positive(t, "frequency_hz");
    e.kasami_bits = static_cast<int>(t.OptionalInteger("kasami_bits", INT32_MIN, INT32_MAX).value_or(e.kasami_bits));
    e.kasami_index = static_cast<int>(t.OptionalInteger("kasami_index", INT32_MIN, INT32_MAX).value_or(e.kasami_index));
    e.clock_ppm = t.OptionalNumber("clock_ppm").value_or(0.0);
    e.jitter_rms_s = t.OptionalNumber("jitter_ns").value_or(0.0) * 1e-9;
    e.delay_s = t.OptionalNumber("delay_s").value_or(0.0);
    e.dark = t.OptionalBool("dark").value_or(false);
    e.drift_hz_per_s = t.OptionalNumber("drift_hz_per_s").value_or(0.0);
    if (e.drift_hz_per_s != 0.0 && e.modulation != Modulation::kSine)
      t.Fail("drift_hz_per_s", "sine emitters only (a Kasami chip rate does not drift here)");
    for (const auto& h : t.NumberRows("harmonics", 2)) {
      if (h[0] != std::floor(h[0]) || std::fabs(h[0]) > 1e6)
        t.Fail("harmonics", "must be an array of [order, relative_amplitude] with a whole order");
      e.harmonics.push_back({static_cast<int>(h[0]), h[1]});
    }
    t.Finish();
    s.emitters.push_back(e);
  }
  for (const TomlTable& t : top.TableArray("occlusion")) {
    Occlusion o;
    o.emitter = static_cast<int>(t.Integer("emitter", INT32_MIN, INT32_MAX));
    if (!ids.count(o.emitter)) t.Fail("emitter", "no [[emitter]] has id " + std::to_string(o.emitter));
    const bool time = t.Has("from_s") || t.Has("to_s");
    const bool region = t.Has("region_x_mm") || t.Has("region_y_mm");
    if (time == region) t.FailTable("give either from_s and to_s, or region_x_mm and region_y_mm");
    if (time) {
      o.kind = Occlusion::Kind::kTime;
      o.from_s = t.Number("from_s", 0.0);
      o.to_s = t.Number("to_s", 0.0);
      if (!(o.to_s > o.from_s)) t.Fail("to_s", "must be > from_s");
    } else {
      o.kind = Occlusion::Kind::kRegion;
      const auto x = t.Numbers("region_x_mm", 2), y = t.Numbers("region_y_mm", 2);
      if (!(x[1] > x[0])) t.Fail("region_x_mm", "must be [min, max] with max > min");
      if (!(y[1] > y[0])) t.Fail("region_y_mm", "must be [min, max] with max > min");
      o.x_min_mm = x[0], o.x_max_mm = x[1], o.y_min_mm = y[0], o.y_max_mm = y[1];
    }
    t.Finish();
    s.occlusions.push_back(o);
  }
  if (const auto t = top.OptionalTable("clipping")) {
    ClippingBursts c;
    const auto n = static_cast<int64_t>(s.window_samples);
    c.every_windows = static_cast<long>(t->Integer("every_windows", 1, INT32_MAX));
    c.first_window = static_cast<long>(t->OptionalInteger("first_window", 0, INT32_MAX).value_or(0));
    c.samples = static_cast<size_t>(t->Integer("samples", 1, n));
    c.offset_samples = static_cast<size_t>(
        t->OptionalInteger("offset_samples", 0, n - static_cast<int64_t>(c.samples)).value_or(0));
    c.high_rail = t->OptionalChoice<bool>("rail", {{"high", true}, {"low", false}}).value_or(true);
    t->Finish();
    s.clipping = c;
  }
  for (const TomlTable& t : top.TableArray("pose")) {
    HeldPose h;
    h.pose = ReadPose(t);
    h.windows = static_cast<int>(t.OptionalInteger("windows", 1, INT32_MAX).value_or(1));
    t.Finish();
    s.poses.push_back(h);
  }
  if (const auto t = top.OptionalTable("path")) {
    Path p;
    const Path::Kind kind = t->Choice<Path::Kind>("kind", {{"line", Path::Kind::kLine}, {"circle", Path::Kind::kCircle}});
    p.kind = kind;
    p.speed_mm_s = Positive(*t, "speed_mm_s");
    p.yaw_rad = t->OptionalNumber("yaw_deg").value_or(0.0) * kRadiansPerDegree;
    p.roll_rad = t->OptionalNumber("roll_deg").value_or(0.0) * kRadiansPerDegree;
    p.pitch_rad = t->OptionalNumber("pitch_deg").value_or(0.0) * kRadiansPerDegree;
    if (kind == Path::Kind::kLine) {
      p.from_mm = Vec3(*t, "from_mm");
      p.to_mm = Vec3(*t, "to_mm");
    } else {
      p.centre_mm = Vec3(*t, "centre_mm");
      p.radius_mm = Positive(*t, "radius_mm");
      p.duration_s = Positive(*t, "duration_s");
    }
    t->Finish();
    s.path = p;
  }
  top.Finish();
  if (s.poses.empty() == !s.path.has_value())
    throw vlp::Error(path, "give the receiver motion as either [[pose]] entries or one [path]");
  ReceiverParamsOf(s);  // refuse now what receiver.toml could not hold
  // A drifting tone must stay a tone (above 0 Hz) to the end of the capture
  // (its length counted, not the poses made: a fuzzed path may be endless).
  double windows = s.path ? std::max(1.0, std::ceil(PathDurationS(*s.path) / WindowS(s))) : 0.0;
  for (const auto& h : s.poses) windows += h.windows;
  const double end_s = windows * WindowS(s);
  for (size_t j = 0; j < s.emitters.size(); ++j) {
    const Emitter& e = s.emitters[j];
    if (e.drift_hz_per_s == 0.0) continue;
    const double f_end = EmitterWaveform(e, s.seed).FrequencyHz(end_s);
    if (!(f_end > 0.0))
      emitters[j].Fail("drift_hz_per_s", "takes the frequency to " + NumberForMessage(f_end) +
                                             " Hz by the end of the capture (" + NumberForMessage(end_s) + " s)");
  }
  return s;
}

config::ReceiverParams ReceiverParamsOf(const Scenario& s) {
  const std::string& file = s.file;
  config::ReceiverParams p;
  if (!(s.sample_rate_hz >= 1 && s.sample_rate_hz <= 4294967295.0 && s.sample_rate_hz == std::floor(s.sample_rate_hz)))
    throw vlp::Error(file, "sample_rate_hz = " + std::to_string(s.sample_rate_hz) +
                               " is not a whole number of Hz (the WAV header and receiver.toml hold whole Hz)");
  p.sample_rate_hz = static_cast<uint32_t>(s.sample_rate_hz);
  p.window_samples = static_cast<uint32_t>(std::min<size_t>(s.window_samples, demod::kMaxWindowSamples + 1));
  bool known = false;
  for (size_t m = 0; m < config::kMethodCount; ++m) {
    if (s.method == config::MethodName(static_cast<config::Method>(m))) {
      p.method = static_cast<config::Method>(m);
      known = true;
    }
  }
  if (!known) throw vlp::Error(file, "method '" + s.method + "' is not one of iq, goertzel, fft, bpf, cdma");
  size_t kasami = 0;
  for (const Emitter& e : s.emitters) kasami += e.modulation == Modulation::kKasami;
  if (kasami > 0 && kasami < s.emitters.size())
    throw vlp::Error(file, "sine and kasami emitters mixed: one receiver method cannot take both");
  if (kasami > 0) {
    if (!s.method_given) p.method = config::Method::kCdma;
    if (p.method != config::Method::kCdma)
      throw vlp::Error(file, "kasami emitters need method = \"cdma\" (not \"" + s.method + "\")");
    p.kasami_bits = static_cast<uint8_t>(std::clamp(s.emitters[0].kasami_bits, 0, 255));
    for (const Emitter& e : s.emitters)
      if (e.kasami_bits != s.emitters[0].kasami_bits)
        throw vlp::Error(file, "kasami emitters with different kasami_bits: one receiver takes one code length");
  } else if (p.method == config::Method::kCdma) {
    throw vlp::Error(file, "method = \"cdma\" needs kasami emitters (modulation = \"kasami\")");
  }
  // Nearest nm (docs/receiver-toml.md).
  p.psd_x_nm = static_cast<uint32_t>(std::llround(std::min(s.receiver.psd_length_x_mm, 1e4) * 1e6));
  p.psd_y_nm = static_cast<uint32_t>(std::llround(std::min(s.receiver.psd_length_y_mm, 1e4) * 1e6));
  if (s.emitters.size() > demod::kMaxEmitters)
    throw vlp::Error(file, std::to_string(s.emitters.size()) + " emitters; the receiver takes at most 8");
  for (const Emitter& e : s.emitters) {
    if (e.id < 0 || e.id > 65535) throw vlp::Error(file, "emitter id " + std::to_string(e.id) + " is outside 0..65535");
    const double mhz = std::round(e.frequency_hz * 1000);
    if (!(mhz >= 1 && mhz <= config::kMaxFrequencyMhz && mhz / 1000 == e.frequency_hz))
      throw vlp::Error(file, "emitter " + std::to_string(e.id) + ": frequency_hz is not a whole number of mHz "
                             "in 0.001..4294967.295 (receiver.toml's unit)");
    config::EmitterParams& out = p.emitter[p.num_emitters++];
    out.id = static_cast<uint16_t>(e.id);
    out.frequency_mhz = static_cast<uint32_t>(mhz);
    if (kasami > 0) out.kasami_index = static_cast<uint16_t>(std::clamp(e.kasami_index, 0, 65535));
  }
  config::CheckParams(p, file);
  return p;
}

std::vector<geometry::Pose<double>> WindowPoses(const Scenario& s) {
  std::vector<geometry::Pose<double>> out;
  for (const auto& h : s.poses)
    for (int i = 0; i < h.windows; ++i) out.push_back(h.pose);
  if (!s.path) return out;
  const Path& p = *s.path;
  const double window_s = WindowS(s);
  const double duration = PathDurationS(p);
  const long windows = std::max(1L, std::lround(std::ceil(duration / window_s)));
  for (long w = 0; w < windows; ++w) {
    const double t = std::min((w + 0.5) * window_s, duration);
    geometry::Pose<double> pose{0, 0, 0, p.yaw_rad, p.roll_rad, p.pitch_rad};
    if (p.kind == Path::Kind::kLine) {
      const double a = duration > 0 ? t / duration : 0.0;
      pose.x_mm = p.from_mm[0] + a * (p.to_mm[0] - p.from_mm[0]);
      pose.y_mm = p.from_mm[1] + a * (p.to_mm[1] - p.from_mm[1]);
      pose.z_mm = p.from_mm[2] + a * (p.to_mm[2] - p.from_mm[2]);
    } else {
      const double angle = p.speed_mm_s * t / p.radius_mm;
      pose.x_mm = p.centre_mm[0] + p.radius_mm * std::cos(angle);
      pose.y_mm = p.centre_mm[1] + p.radius_mm * std::sin(angle);
      pose.z_mm = p.centre_mm[2];
    }
    out.push_back(pose);
  }
  return out;
}

}  // namespace vlp::sim
