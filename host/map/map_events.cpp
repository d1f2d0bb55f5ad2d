#include "vlp/common/output_table.h"
#include "vlp/map/map_events.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "vlp/common/number_format.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/live/live_pipeline.h"
#include "vlp/locate/locate_file.h"
#include "vlp/receiver/measurement.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::map {
namespace {

using live::LiveFix;

// chi-square quantile, 2 degrees of freedom, p = 0.95: -2 ln(1 - 0.95).
const double kChi2TwoDof95 = -2.0 * std::log(0.05);

struct FixContext {
  uint64_t n;
  const LiveFix& fix;
};

template <typename Context>
struct Writer {
  EventField field;
  std::string (*value)(const Context&);  // the field's JSON text
};

std::string Number(const char* format, double v) {
  if (!std::isfinite(v)) return "null";
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return WithoutNegativeZeros(text);
}

std::string Integer(uint64_t v) { return std::to_string(v); }

// The fixes CSV column's text (locate::FixColumns(): its format and value),
// as a JSON number: the value a reader of the CSV line gets.
std::string CsvNumber(const char* column, const locate::WindowFix& fix) {
  for (const locate::FixColumn& c : locate::FixColumns())
    if (std::strcmp(c.name, column) == 0 && c.printf_format != nullptr) return Number(c.printf_format, c.value(fix));
  throw std::logic_error(std::string("map: no numeric fixes CSV column '") + column + "'");
}

// A pose field: null for a window without a pose (no_fix), as the CSV's empty field.
std::string PoseNumber(const char* column, const locate::WindowFix& fix) {
  return fix.has_pose() ? CsvNumber(column, fix) : "null";
}

template <typename Context>
std::string Object(const std::vector<Writer<Context>>& writers, const Context& context) {
  std::string out = "{";
  for (const auto& w : writers) {
    if (out.size() > 1) out += ',';
    out += JsonString(w.field.name) + ":" + w.value(context);
  }
  return out + "}";
}

template <typename Context>
std::vector<EventField> Fields(const std::vector<Writer<Context>>& writers) {
  std::vector<EventField> fields;
  for (const auto& w : writers) fields.push_back(w.field);
  return fields;
}

const std::vector<Writer<calib::EmitterPosition>>& EmitterWriters() {
  using E = calib::EmitterPosition;
  static const std::vector<Writer<E>> writers = {
      {{"id", "", "emitter id (calib.toml, the impact rows' `emitter`)"}, [](const E& e) { return JsonString(e.id); }},
      {{"x_mm", "mm", "position x, site frame"}, [](const E& e) { return Number("%.4f", e.xyz_mm[0]); }},
      {{"y_mm", "mm", "position y"}, [](const E& e) { return Number("%.4f", e.xyz_mm[1]); }},
      {{"z_mm", "mm", "position z"}, [](const E& e) { return Number("%.4f", e.xyz_mm[2]); }},
  };
  return writers;
}

const std::vector<Writer<calib::Calibration>>& SiteWriters() {
  using C = calib::Calibration;
  static const std::vector<Writer<C>> writers = {
      {{"emitters", "", "the calibration's emitters (below)"},
       [](const C& c) {
         std::string out = "[";
         for (const auto& e : c.emitters) out += (out.size() > 1 ? "," : "") + Object(EmitterWriters(), e);
         return out + "]";
       }},
      {{"plane_z_mm", "mm", "lens height of the receiver's motion plane"},
       [](const C& c) { return Number("%.4f", c.plane_z_mm); }},
      {{"flag_bits", "", "the impact rows' flag bits by name (include/vlp/receiver/measurement.h), {\"clipped\": 1, ...}"},
       [](const C&) {
         const std::pair<const char*, unsigned> bits[] = {{"clipped", kFlagClipped},
                                                          {"low_signal", kFlagLowSignal},
                                                          {"overrun", kFlagOverrun},
                                                          {"invalid", kFlagInvalid},
                                                          {"off_psd", kFlagOffPsd},
                                                          {"not_detected", kFlagNotDetected},
                                                          {"interference", kFlagInterference}};
         std::string out = "{";
         for (const auto& [name, bit] : bits) out += (out.size() > 1 ? "," : "") + JsonString(name) + ":" + Integer(bit);
         return out + "}";
       }},
  };
  return writers;
}

const std::vector<Writer<live::LiveStats>>& CountWriters() {
  using S = live::LiveStats;
  static const std::vector<Writer<S>> writers = {
      {{"windows", "", "windows written so far"}, [](const S& s) { return Integer(s.fixes + s.no_fix); }},
      {{"fixes", "", "of them with a fix"}, [](const S& s) { return Integer(s.fixes); }},
      {{"no_fix", "", "of them without a fix"}, [](const S& s) { return Integer(s.no_fix); }},
      {{"missing_frames", "", "frames missing (sequence gaps)"},
       [](const S& s) { return Integer(s.frames.missing_frames); }},
      {{"rejected_frames", "", "frames rejected (CRC, length, ...; input that is not a frame)"},
       [](const S& s) { return Integer(s.frames.rejected); }},
      {{"overrun_windows", "", "windows with samples lost to ring overruns"},
       [](const S& s) { return Integer(s.overrun_windows); }},
      {{"dropped_frames", "", "frames the firmware could not send (its counter)"},
       [](const S& s) { return Integer(s.dropped_frames); }},
      {{"host_lost_frames", "", "frames the host dropped unread"}, [](const S& s) { return Integer(s.host_lost_frames); }},
      {{"flagged_rows", "", "emitter rows with flags (not used)"}, [](const S& s) { return Integer(s.flagged_rows); }},
  };
  return writers;
}

const std::vector<Writer<Ellipse>>& EllipseWriters() {
  static const std::vector<Writer<Ellipse>> writers = {
      {{"major_mm", "mm", "semi-major axis"}, [](const Ellipse& e) { return Number("%.6g", e.major_mm); }},
      {{"minor_mm", "mm", "semi-minor axis"}, [](const Ellipse& e) { return Number("%.6g", e.minor_mm); }},
      {{"angle_deg", "deg", "major axis from +x towards +y, (-90, 90]"},
       [](const Ellipse& e) { return Number("%.3f", e.angle_deg); }},
  };
  return writers;
}

std::string Covariance(const FixContext& c, int i, int j) {
  return c.fix.fix.has_pose() ? Number("%.9g", c.fix.fix.fix.covariance(i, j)) : "null";
}

const std::vector<Writer<FixContext>>& FixWriters() {
  using C = FixContext;
  static const std::vector<Writer<C>> writers = {
      {{"n", "", "event number, also the SSE id: 1 for the first window written, +1 per window"},
       [](const C& c) { return Integer(c.n); }},
      {{"window", "", "fixes CSV `window`"}, [](const C& c) { return CsvNumber("window", c.fix.fix); }},
      {{"t_s", "s", "fixes CSV `t_s`"}, [](const C& c) { return CsvNumber("t_s", c.fix.fix); }},
      {{"ok", "", "true: a position to use (status ok or excluded:ID); false: inconsistent (pose shown, flagged) or no_fix (pose fields null)"},
       [](const C& c) { return std::string(c.fix.fix.located() ? "true" : "false"); }},
      {{"status", "", "fixes CSV `status` (commas as ';')"},
       [](const C& c) {
         std::string status = locate::FixStatus(c.fix.fix);
         for (char& ch : status) ch = ch == ',' ? ';' : ch;
         return JsonString(status);
       }},
      {{"detail", "", "fixes CSV `detail`: the reason behind the status"}, [](const C& c) { return JsonString(c.fix.fix.detail); }},
      {{"quality", "", "0..100, how far the fix can be trusted (0 without a fix)"},
       [](const C& c) { return Integer(static_cast<uint64_t>(std::max(0, c.fix.fix.fix.quality))); }},
      {{"x_mm", "mm", "fixes CSV `x_mm`; null without a position"}, [](const C& c) { return PoseNumber("x_mm", c.fix.fix); }},
      {{"y_mm", "mm", "fixes CSV `y_mm`"}, [](const C& c) { return PoseNumber("y_mm", c.fix.fix); }},
      {{"z_mm", "mm", "fixes CSV `z_mm`"}, [](const C& c) { return PoseNumber("z_mm", c.fix.fix); }},
      {{"yaw_deg", "deg", "fixes CSV `yaw_deg`"}, [](const C& c) { return PoseNumber("yaw_deg", c.fix.fix); }},
      {{"sigma_x_mm", "mm", "fixes CSV `sigma_x_mm`"}, [](const C& c) { return PoseNumber("sigma_x_mm", c.fix.fix); }},
      {{"sigma_y_mm", "mm", "fixes CSV `sigma_y_mm`"}, [](const C& c) { return PoseNumber("sigma_y_mm", c.fix.fix); }},
      {{"cov_xx_mm2", "mm^2", "covariance of x (the fix's covariance matrix)"},
       [](const C& c) { return Covariance(c, 0, 0); }},
      {{"cov_xy_mm2", "mm^2", "covariance of x and y"}, [](const C& c) { return Covariance(c, 0, 1); }},
      {{"cov_yy_mm2", "mm^2", "covariance of y"}, [](const C& c) { return Covariance(c, 1, 1); }},
      {{"ellipse95", "", "95 % confidence ellipse of x, y (below); null without a position"},
       [](const C& c) {
         const auto& fix = c.fix.fix.fix;
         Ellipse e;
         if (!c.fix.fix.has_pose() || !Ellipse95(fix.covariance(0, 0), fix.covariance(0, 1), fix.covariance(1, 1), &e))
           return std::string("null");
         return Object(EllipseWriters(), e);
       }},
      {{"emitters_used", "", "fixes CSV `emitters_used`"},
       [](const C& c) { return CsvNumber("emitters_used", c.fix.fix); }},
      {{"residual_um", "um", "fixes CSV `residual_um`; null without a fix"},
       [](const C& c) { return CsvNumber("residual_um", c.fix.fix); }},
      {{"excluded", "", "ids of the emitters left out of the fix: impact point off the PSD, then by the chi^2 test (as `status`)"},
       [](const C& c) {
         std::string out = "[";
         for (const auto* ids : {&c.fix.fix.off_psd, &c.fix.fix.excluded})
           for (const uint16_t id : *ids) out += (out.size() > 1 ? "," : "") + std::to_string(id);
         return out + "]";
       }},
      {{"rows", "", "the window's impact rows as received, one per emitter (docs/impact-rows.md); flags != 0: not used"},
       [](const C& c) {
         if (c.fix.rows == nullptr) return std::string("[]");
         std::string out = "[";
         for (const rows::ImpactRow& row : *c.fix.rows) {
           std::string object = "{";
           for (const rows::Column& column : rows::Columns()) {
             if ((column.set & (rows::kImpactColumns | rows::kLinkColumns)) == 0) continue;
             if (object.size() > 1) object += ',';
             object += JsonString(column.name) + ":" + rows::FormatField(column, row);
           }
           out += (out.size() > 1 ? "," : "") + object + "}";
         }
         return out + "]";
       }},
      {{"counts", "", "the run's counters up to this window (below); null if not known"},
       [](const C& c) { return c.fix.stats == nullptr ? std::string("null") : Object(CountWriters(), *c.fix.stats); }},
  };
  return writers;
}

const std::vector<Writer<uint64_t>>& EndWriters() {
  static const std::vector<Writer<uint64_t>> writers = {
      {{"last_n", "", "number of the last fix event (0: none): the run wrote this many windows"},
       [](const uint64_t& n) { return Integer(n); }},
  };
  return writers;
}

}  // namespace

const std::vector<EventField>& SiteEventFields() {
  static const std::vector<EventField> fields = Fields(SiteWriters());
  return fields;
}
const std::vector<EventField>& SiteEmitterFields() {
  static const std::vector<EventField> fields = Fields(EmitterWriters());
  return fields;
}
const std::vector<EventField>& FixEventFields() {
  static const std::vector<EventField> fields = Fields(FixWriters());
  return fields;
}
const std::vector<EventField>& FixCountFields() {
  static const std::vector<EventField> fields = Fields(CountWriters());
  return fields;
}
const std::vector<EventField>& EllipseFields() {
  static const std::vector<EventField> fields = Fields(EllipseWriters());
  return fields;
}
const std::vector<EventField>& EndEventFields() {
  static const std::vector<EventField> fields = Fields(EndWriters());
  return fields;
}

std::string SiteEventData(const calib::Calibration& calibration) { return Object(SiteWriters(), calibration); }

std::string FixEventData(uint64_t n, const LiveFix& fix) { return Object(FixWriters(), FixContext{n, fix}); }

std::string EndEventData(uint64_t last_n) { return Object(EndWriters(), last_n); }

bool Ellipse95(double xx, double xy, double yy, Ellipse* ellipse) {
  if (!std::isfinite(xx) || !std::isfinite(xy) || !std::isfinite(yy)) return false;
  // Eigenvalues of the symmetric 2x2 matrix: mean +- radius.
  const double mean = 0.5 * (xx + yy);
  const double radius = std::hypot(0.5 * (xx - yy), xy);
  const double big = mean + radius, small = mean - radius;
  // Rounding may leave a singular matrix's small eigenvalue slightly negative.
  const double tolerance = 1e-12 * std::max(std::abs(big), 1e-300);
  if (!(xx >= 0 && yy >= 0 && small >= -tolerance)) return false;
  ellipse->major_mm = std::sqrt(kChi2TwoDof95 * big);
  ellipse->minor_mm = std::sqrt(kChi2TwoDof95 * std::max(small, 0.0));
  double angle = 0.5 * std::atan2(2 * xy, xx - yy) * geometry::kDegreesPerRadian;
  if (angle <= -90) angle += 180;
  ellipse->angle_deg = angle;
  return true;
}

}  // namespace vlp::map
