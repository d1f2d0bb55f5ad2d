#include "vlp/sim/scenario.h"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <set>

#include "vlp/common/error.h"

namespace vlp::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

class Reader {
 public:
  Reader(std::string file, const toml::table& t, std::string where, std::set<std::string> allowed)
      : file_(std::move(file)), t_(t), where_(std::move(where)) {
    for (auto&& [k, v] : t) {
      (void)v;
      const std::string key(k.str());
      if (!allowed.count(key)) throw vlp::Error(file_, "unknown key '" + Name(key) + "'");
    }
  }
  std::string Name(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  bool Has(const std::string& key) const { return t_.contains(key); }
  double Number(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const auto* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw vlp::Error(file_, "missing key '" + Name(key) + "'");
    }
    auto v = n->value<double>();
    if (!v || !std::isfinite(*v)) throw vlp::Error(file_, "key '" + Name(key) + "' must be a finite number");
    return *v;
  }
  long Integer(const std::string& key, std::optional<long> fallback = std::nullopt) const {
    const auto* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw vlp::Error(file_, "missing key '" + Name(key) + "'");
    }
    if (!n->is_integer()) throw vlp::Error(file_, "key '" + Name(key) + "' must be an integer");
    return static_cast<long>(*n->value<int64_t>());
  }
  std::string String(const std::string& key, std::optional<std::string> fallback = std::nullopt) const {
    const auto* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw vlp::Error(file_, "missing key '" + Name(key) + "'");
    }
    if (!n->is_string()) throw vlp::Error(file_, "key '" + Name(key) + "' must be a string");
    return *n->value<std::string>();
  }
  std::array<double, 3> Vec3(const std::string& key, std::optional<std::array<double, 3>> fallback = std::nullopt) const {
    const auto* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw vlp::Error(file_, "missing key '" + Name(key) + "'");
    }
    const auto* a = n->as_array();
    if (!a || a->size() != 3) throw vlp::Error(file_, "key '" + Name(key) + "' must be an array of 3 numbers");
    std::array<double, 3> out{};
    for (size_t i = 0; i < 3; ++i) {
      auto v = (*a)[i].value<double>();
      if (!v || !std::isfinite(*v)) throw vlp::Error(file_, "key '" + Name(key) + "' must be an array of 3 numbers");
      out[i] = *v;
    }
    return out;
  }
  const toml::table* Table(const std::string& key) const {
    const auto* n = t_.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) throw vlp::Error(file_, "key '" + Name(key) + "' must be a table");
    return n->as_table();
  }
  std::vector<const toml::table*> TableArray(const std::string& key) const {
    std::vector<const toml::table*> out;
    const auto* n = t_.get(key);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) throw vlp::Error(file_, "key '" + Name(key) + "' must be an array of tables ([[" + key + "]])");
    for (auto&& e : *a) {
      if (!e.is_table()) throw vlp::Error(file_, "key '" + Name(key) + "' must be an array of tables");
      out.push_back(e.as_table());
    }
    return out;
  }
  const std::string& file() const { return file_; }
  const toml::table& table() const { return t_; }

 private:
  std::string file_;
  const toml::table& t_;
  std::string where_;
};

void Positive(const std::string& file, const std::string& key, double v) {
  if (!(v > 0.0)) throw vlp::Error(file, "key '" + key + "' must be > 0");
}

geometry::Pose<double> ReadPose(const Reader& r) {
  const auto p = r.Vec3("position_mm");
  return {p[0], p[1], p[2], r.Number("yaw_deg", 0.0) * kDeg, r.Number("roll_deg", 0.0) * kDeg,
          r.Number("pitch_deg", 0.0) * kDeg};
}

}  // namespace

Scenario LoadScenario(const std::string& path) {
  toml::table root;
  if (!std::ifstream(path)) throw vlp::Error(path, "cannot open scenario file");
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw vlp::Error(path, std::string("TOML syntax error: ") + std::string(e.description()) + " (line " +
                               std::to_string(e.source().begin.line) + ")");
  }
  Scenario s;
  s.file = path;
  const Reader top(path, root, "",
                   {"sample_rate_hz", "window_samples", "seed", "method", "psd", "lens", "adc", "ambient",
                    "noise", "wall", "emitter", "pose", "path"});
  s.sample_rate_hz = top.Number("sample_rate_hz");
  Positive(path, "sample_rate_hz", s.sample_rate_hz);
  const long window = top.Integer("window_samples");
  if (window < 1) throw vlp::Error(path, "key 'window_samples' must be >= 1");
  s.window_samples = static_cast<size_t>(window);
  s.seed = static_cast<uint64_t>(top.Integer("seed", 1));
  s.method = top.String("method", std::string("iq"));

  Receiver& rx = s.receiver;
  if (const auto* t = top.Table("psd")) {
    const Reader r(path, *t, "psd", {"length_x_mm", "length_y_mm", "bandwidth_hz", "responsivity_a_per_w"});
    rx.psd_length_x_mm = r.Number("length_x_mm", rx.psd_length_x_mm);
    rx.psd_length_y_mm = r.Number("length_y_mm", rx.psd_length_y_mm);
    rx.bandwidth_hz = r.Number("bandwidth_hz", rx.bandwidth_hz);
    rx.responsivity_a_per_w = r.Number("responsivity_a_per_w", rx.responsivity_a_per_w);
    Positive(path, "psd.length_x_mm", rx.psd_length_x_mm);
    Positive(path, "psd.length_y_mm", rx.psd_length_y_mm);
  }
  if (const auto* t = top.Table("lens")) {
    const Reader r(path, *t, "lens",
                   {"focal_length_mm", "cx_mm", "cy_mm", "k1", "k2", "aperture_area_mm2", "misalignment_deg"});
    rx.intrinsics.f_mm = r.Number("focal_length_mm", rx.intrinsics.f_mm);
    rx.intrinsics.cx_mm = r.Number("cx_mm", 0.0);
    rx.intrinsics.cy_mm = r.Number("cy_mm", 0.0);
    rx.intrinsics.k1 = r.Number("k1", 0.0);
    rx.intrinsics.k2 = r.Number("k2", 0.0);
    rx.aperture_area_mm2 = r.Number("aperture_area_mm2", rx.aperture_area_mm2);
    const auto m = r.Vec3("misalignment_deg", std::array<double, 3>{0, 0, 0});
    rx.misalignment = {m[0] * kDeg, m[1] * kDeg, m[2] * kDeg};
    Positive(path, "lens.focal_length_mm", rx.intrinsics.f_mm);
  }
  if (const auto* t = top.Table("adc")) {
    const Reader r(path, *t, "adc", {"bits", "full_scale_ua"});
    rx.adc_bits = static_cast<int>(r.Integer("bits", rx.adc_bits));
    rx.adc_full_scale_ua = r.Number("full_scale_ua", rx.adc_full_scale_ua);
    if (rx.adc_bits < 1 || rx.adc_bits > 16) throw vlp::Error(path, "key 'adc.bits' must be 1..16");
    Positive(path, "adc.full_scale_ua", rx.adc_full_scale_ua);
  }
  if (const auto* t = top.Table("ambient")) {
    const Reader r(path, *t, "ambient", {"dc_ua", "flicker_depth", "flicker_hz"});
    rx.ambient_dc_ua = r.Number("dc_ua", 0.0);
    rx.flicker_depth = r.Number("flicker_depth", 0.0);
    rx.flicker_hz = r.Number("flicker_hz", 100.0);
  }
  if (const auto* t = top.Table("noise")) {
    const Reader r(path, *t, "noise", {"snr_dbhz", "bandwidth_hz", "snr_db", "rms_ua"});
    const int given = r.Has("snr_dbhz") + r.Has("snr_db") + r.Has("rms_ua");
    if (given > 1) throw vlp::Error(path, "noise: give only one of snr_dbhz, snr_db, rms_ua");
    if (r.Has("snr_dbhz")) {
      s.noise.kind = NoiseKind::kSnrDbHz;
      s.noise.snr = r.Number("snr_dbhz");
      s.noise.bandwidth_hz = r.Number("bandwidth_hz", s.sample_rate_hz / 2.0);
    } else if (r.Has("snr_db")) {
      s.noise.kind = NoiseKind::kSnrDb;
      s.noise.snr = r.Number("snr_db");
    } else if (r.Has("rms_ua")) {
      s.noise.kind = NoiseKind::kRms;
      s.noise.rms_ua = r.Number("rms_ua");
    }
    if (r.Has("bandwidth_hz") && s.noise.kind != NoiseKind::kSnrDbHz)
      throw vlp::Error(path, "key 'noise.bandwidth_hz' only goes with noise.snr_dbhz");
  }
  if (const auto* t = top.Table("wall")) {
    const Reader r(path, *t, "wall", {"corner_mm", "edge_u_mm", "edge_v_mm", "reflectance", "patches_u", "patches_v"});
    Wall w;
    w.corner_mm = r.Vec3("corner_mm");
    w.edge_u_mm = r.Vec3("edge_u_mm");
    w.edge_v_mm = r.Vec3("edge_v_mm");
    w.reflectance = r.Number("reflectance", w.reflectance);
    w.patches_u = static_cast<int>(r.Integer("patches_u", w.patches_u));
    w.patches_v = static_cast<int>(r.Integer("patches_v", w.patches_v));
    if (w.patches_u < 1 || w.patches_v < 1) throw vlp::Error(path, "wall: patches_u and patches_v must be >= 1");
    s.wall = w;
  }
  const auto emitters = top.TableArray("emitter");
  if (emitters.empty()) throw vlp::Error(path, "no [[emitter]] given");
  std::set<int> ids;
  for (size_t i = 0; i < emitters.size(); ++i) {
    const std::string where = "emitter[" + std::to_string(i) + "]";
    const Reader r(path, *emitters[i], where,
                   {"id", "position_mm", "normal", "half_power_angle_deg", "power_w", "modulation_depth",
                    "modulation", "frequency_hz", "kasami_bits", "kasami_index", "clock_ppm", "jitter_ns",
                    "delay_s", "harmonics"});
    Emitter e;
    e.id = static_cast<int>(r.Integer("id"));
    if (!ids.insert(e.id).second) throw vlp::Error(path, where + ": duplicate emitter id " + std::to_string(e.id));
    e.position_mm = r.Vec3("position_mm");
    e.normal = r.Vec3("normal", e.normal);
    e.half_power_angle_deg = r.Number("half_power_angle_deg", e.half_power_angle_deg);
    if (!(e.half_power_angle_deg > 0.0 && e.half_power_angle_deg < 90.0))
      throw vlp::Error(path, "key '" + where + ".half_power_angle_deg' must be in (0, 90)");
    e.power_w = r.Number("power_w", e.power_w);
    e.modulation_depth = r.Number("modulation_depth", e.modulation_depth);
    const std::string mod = r.String("modulation", std::string("sine"));
    if (mod == "sine") {
      e.modulation = Modulation::kSine;
    } else if (mod == "kasami") {
      e.modulation = Modulation::kKasami;
    } else {
      throw vlp::Error(path, "key '" + where + ".modulation' must be \"sine\" or \"kasami\"");
    }
    e.frequency_hz = r.Number("frequency_hz");
    Positive(path, where + ".frequency_hz", e.frequency_hz);
    e.kasami_bits = static_cast<int>(r.Integer("kasami_bits", e.kasami_bits));
    e.kasami_index = static_cast<int>(r.Integer("kasami_index", e.kasami_index));
    e.clock_ppm = r.Number("clock_ppm", 0.0);
    e.jitter_rms_s = r.Number("jitter_ns", 0.0) * 1e-9;
    e.delay_s = r.Number("delay_s", 0.0);
    if (const auto* n = r.table().get("harmonics")) {
      const auto* a = n->as_array();
      if (!a) throw vlp::Error(path, "key '" + where + ".harmonics' must be an array of [order, relative_amplitude]");
      for (auto&& h : *a) {
        const auto* pair = h.as_array();
        if (!pair || pair->size() != 2 || !(*pair)[0].is_integer() || !(*pair)[1].value<double>())
          throw vlp::Error(path, "key '" + where + ".harmonics' must be an array of [order, relative_amplitude]");
        e.harmonics.push_back({static_cast<int>(*(*pair)[0].value<int64_t>()), *(*pair)[1].value<double>()});
      }
    }
    s.emitters.push_back(e);
  }
  for (const auto* t : top.TableArray("pose")) {
    const Reader r(path, *t, "pose", {"position_mm", "yaw_deg", "roll_deg", "pitch_deg", "windows"});
    HeldPose h;
    h.pose = ReadPose(r);
    h.windows = static_cast<int>(r.Integer("windows", 1));
    if (h.windows < 1) throw vlp::Error(path, "key 'pose.windows' must be >= 1");
    s.poses.push_back(h);
  }
  if (const auto* t = top.Table("path")) {
    const Reader r(path, *t, "path",
                   {"kind", "from_mm", "to_mm", "centre_mm", "radius_mm", "duration_s", "speed_mm_s", "yaw_deg",
                    "roll_deg", "pitch_deg"});
    Path p;
    const std::string kind = r.String("kind");
    p.speed_mm_s = r.Number("speed_mm_s");
    Positive(path, "path.speed_mm_s", p.speed_mm_s);
    p.yaw_rad = r.Number("yaw_deg", 0.0) * kDeg;
    p.roll_rad = r.Number("roll_deg", 0.0) * kDeg;
    p.pitch_rad = r.Number("pitch_deg", 0.0) * kDeg;
    if (kind == "line") {
      p.kind = Path::Kind::kLine;
      p.from_mm = r.Vec3("from_mm");
      p.to_mm = r.Vec3("to_mm");
    } else if (kind == "circle") {
      p.kind = Path::Kind::kCircle;
      p.centre_mm = r.Vec3("centre_mm");
      p.radius_mm = r.Number("radius_mm");
      p.duration_s = r.Number("duration_s");
      Positive(path, "path.radius_mm", p.radius_mm);
      Positive(path, "path.duration_s", p.duration_s);
    } else {
      throw vlp::Error(path, "key 'path.kind' must be \"line\" or \"circle\"");
    }
    s.path = p;
  }
  if (s.poses.empty() == !s.path.has_value())
    throw vlp::Error(path, "give the receiver motion as either [[pose]] entries or one [path]");
  return s;
}

std::vector<geometry::Pose<double>> WindowPoses(const Scenario& s) {
  std::vector<geometry::Pose<double>> out;
  for (const auto& h : s.poses)
    for (int i = 0; i < h.windows; ++i) out.push_back(h.pose);
  if (!s.path) return out;
  const Path& p = *s.path;
  const double window_s = static_cast<double>(s.window_samples) / s.sample_rate_hz;
  double duration = p.duration_s;
  if (p.kind == Path::Kind::kLine) {
    const double dx = p.to_mm[0] - p.from_mm[0], dy = p.to_mm[1] - p.from_mm[1], dz = p.to_mm[2] - p.from_mm[2];
    duration = std::sqrt(dx * dx + dy * dy + dz * dz) / p.speed_mm_s;
  }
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
