// The live map's Server-Sent Events (docs/live-map.md): the data of each
// event as one line of JSON, built from the calibration and from each
// window `vlp live` writes (live::LiveFix), never from the CSV text. Every
// field is listed once in the tables below with its unit and meaning; the
// writers go through the same tables, and tests/host/map checks
// docs/live-map.md against them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/live/fix_sink.h"

namespace vlp::map {

struct EventField {
  const char* name;
  const char* unit;
  const char* meaning;
};

// The `site` event: {"emitters": [...], ...} and each element of "emitters".
const std::vector<EventField>& SiteEventFields();
const std::vector<EventField>& SiteEmitterFields();
// The `fix` event, its "counts" object and its "ellipse95" object. Each
// element of "rows" is an impact row as `vlp decode --format jsonl` writes
// it (docs/impact-rows.md: the codec's impact and link columns).
const std::vector<EventField>& FixEventFields();
const std::vector<EventField>& FixCountFields();
const std::vector<EventField>& EllipseFields();
// The `end` event.
const std::vector<EventField>& EndEventFields();

std::string SiteEventData(const calib::Calibration& calibration);
// n: the event's number (1 for the first window written), also its SSE id.
std::string FixEventData(uint64_t n, const live::LiveFix& fix);
std::string EndEventData(uint64_t last_n);

// The 95 % confidence ellipse of a 2-D normal position with covariance
// [[xx, xy], [xy, yy]] (mm^2): semi-axes sqrt(chi2_2(0.95) * eigenvalue),
// chi2_2(0.95) = -2 ln 0.05, the major axis at angle_deg from +x towards +y.
// False (and nothing set) unless the matrix is finite and positive
// semi-definite.
struct Ellipse {
  double major_mm = 0, minor_mm = 0, angle_deg = 0;
};
bool Ellipse95(double xx, double xy, double yy, Ellipse* ellipse);

// A JSON string literal (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& text);

}  // namespace vlp::map
