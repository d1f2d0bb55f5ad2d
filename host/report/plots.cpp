// The report's five plots, each one routine drawing with cairo (SVG and PNG alike).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "vlp/report/report.h"

namespace vlp::report {
namespace {

constexpr double kWidth = 640, kHeight = 420;
constexpr double kTitleSize = 14, kLabelSize = 11, kTickSize = 9.5;

struct Rgb {
  double r, g, b;
};
// Tableau's ten colours, for emitters.
constexpr Rgb kPalette[] = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                            {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                            {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                            {0.090, 0.745, 0.812}};
constexpr Rgb kFixColour = {0.122, 0.467, 0.706}, kBad = {0.839, 0.153, 0.157}, kInk = {0.1, 0.1, 0.1},
              kGrid = {0.88, 0.88, 0.88};

void Colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// Viridis, by five stops, linear between them (t in 0..1).
Rgb Viridis(double t) {
  static constexpr Rgb kStops[] = {{0.267, 0.005, 0.329}, {0.229, 0.322, 0.546}, {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  const Rgb a = kStops[i], b = kStops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

// halign/valign: 0 left/top, 0.5 centre, 1 right/bottom of the text's box.
void Text(cairo_t* cr, double x, double y, const std::string& text, double size, double halign = 0,
          double valign = 0.5, bool vertical = false) {
  UseReportFont(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (vertical) cairo_rotate(cr, -M_PI / 2);
  // Baseline placed so that [ascent, descent] sits at valign.
  cairo_move_to(cr, -halign * e.x_advance, fe.ascent - valign * (fe.ascent + fe.descent));
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
  cairo_new_path(cr);  // show_text leaves a current point a later arc would join
}

std::string Format(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = decimals > 0 ? "0." + std::string(decimals, '0') : "0";
  return s;
}

struct Ticks {
  std::vector<double> at;
  int decimals = 0;
};

Ticks NiceTicks(double lo, double hi, int target = 6) {
  Ticks t;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (!std::isfinite(step) || !(step > 0)) return t;
  // By index, so that no addition can stall on a step below the values' precision.
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  for (double i = first; i <= last && t.at.size() < 50; ++i) t.at.push_back(i == 0 ? 0.0 : i * step);
  return t;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  // Padded by `pad` of the span; a point or nothing gets +-min_half.
  void Pad(double pad, double min_half) {
    if (empty()) lo = hi = 0;
    const double half = std::max((hi - lo) / 2 * (1 + 2 * pad), min_half), mid = (lo + hi) / 2;
    lo = mid - half;
    hi = mid + half;
  }
};

struct Axes {
  double left, top, width, height;  // the plot area
  Range x, y;
  double X(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double Y(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
  // Widens one range so that a unit is as long on both axes (floor plans).
  void EqualAspect() {
    const double sx = (x.hi - x.lo) / width, sy = (y.hi - y.lo) / height, s = std::max(sx, sy);
    const double mx = (x.lo + x.hi) / 2, my = (y.lo + y.hi) / 2;
    x = {mx - s * width / 2, mx + s * width / 2};
    y = {my - s * height / 2, my + s * height / 2};
  }
  void Clip(cairo_t* cr) const {
    cairo_rectangle(cr, left, top, width, height);
    cairo_clip(cr);
  }
};

Axes MakeAxes(double right_margin = 24) { return {66, 40, kWidth - 66 - right_margin, kHeight - 40 - 52, {}, {}}; }

void Title(cairo_t* cr, const std::string& title) {
  Colour(cr, kInk);
  Text(cr, kWidth / 2, 18, title, kTitleSize, 0.5);
}

// Grid, frame, ticks and labels.
void Frame(cairo_t* cr, const Axes& a, const std::string& xlabel, const std::string& ylabel) {
  const Ticks xt = NiceTicks(a.x.lo, a.x.hi), yt = NiceTicks(a.y.lo, a.y.hi, 5);
  cairo_set_line_width(cr, 0.6);
  Colour(cr, kGrid);
  for (double v : xt.at) {
    cairo_move_to(cr, a.X(v), a.top);
    cairo_line_to(cr, a.X(v), a.top + a.height);
  }
  for (double v : yt.at) {
    cairo_move_to(cr, a.left, a.Y(v));
    cairo_line_to(cr, a.left + a.width, a.Y(v));
  }
  cairo_stroke(cr);
  Colour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, a.left, a.top, a.width, a.height);
  cairo_stroke(cr);
  for (double v : xt.at) {
    cairo_move_to(cr, a.X(v), a.top + a.height);
    cairo_line_to(cr, a.X(v), a.top + a.height + 4);
    Text(cr, a.X(v), a.top + a.height + 6, Format(v, xt.decimals), kTickSize, 0.5, 0);
  }
  for (double v : yt.at) {
    cairo_move_to(cr, a.left - 4, a.Y(v));
    cairo_line_to(cr, a.left, a.Y(v));
    Text(cr, a.left - 6, a.Y(v), Format(v, yt.decimals), kTickSize, 1, 0.5);
  }
  cairo_stroke(cr);
  Text(cr, a.left + a.width / 2, a.top + a.height + 24, xlabel, kLabelSize, 0.5, 0);
  Text(cr, 14, a.top + a.height / 2, ylabel, kLabelSize, 0.5, 0.5, true);
}

void Cross(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x - r, y - r);
  cairo_line_to(cr, x + r, y + r);
  cairo_move_to(cr, x - r, y + r);
  cairo_line_to(cr, x + r, y - r);
}

// A legend box in the top-left corner of the area; each entry draws its own symbol at (x, y).
struct LegendEntry {
  std::string label;
  std::function<void(cairo_t*, double, double)> symbol;
};
void Legend(cairo_t* cr, const Axes& a, const std::vector<LegendEntry>& entries, bool right = false) {
  if (entries.empty()) return;
  UseReportFont(cr, kTickSize);
  double w = 0;
  for (const auto& e : entries) {
    cairo_text_extents_t ext;
    cairo_text_extents(cr, e.label.c_str(), &ext);
    w = std::max(w, ext.x_advance);
  }
  const double line = 15, bw = w + 34, bh = line * entries.size() + 8;
  const double x0 = right ? a.left + a.width - bw - 8 : a.left + 8, y0 = a.top + 8;
  cairo_rectangle(cr, x0, y0, bw, bh);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_fill_preserve(cr);
  Colour(cr, {0.6, 0.6, 0.6});
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = y0 + 4 + line * (i + 0.5);
    cairo_save(cr);
    entries[i].symbol(cr, x0 + 13, y);
    cairo_restore(cr);
    Colour(cr, kInk);
    Text(cr, x0 + 26, y, entries[i].label, kTickSize, 0, 0.5);
  }
}

void NoData(cairo_t* cr, const Axes& a, const std::string& why) {
  Colour(cr, {0.45, 0.45, 0.45});
  Text(cr, a.left + a.width / 2, a.top + a.height / 2, why, kLabelSize, 0.5, 0.5);
}

std::string Count(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---- the plots

Plot TrackPlot(const ReportData& d) {
  return {"track", "The fixes (status ok or excluded:ID) in window order in the site frame; squares: the true positions; red crosses: positions whose status is not ok", kWidth, kHeight, [&d](cairo_t* cr) {
            Axes a = MakeAxes();
            std::vector<std::pair<double, double>> good, bad, truth;
            std::set<std::pair<double, double>> truth_seen;
            for (const FixPoint& f : d.fixes) {
              if (f.has_position) (IsGood(f) ? good : bad).push_back({f.x_mm, f.y_mm});
              if (f.has_truth && truth_seen.insert({f.true_x_mm, f.true_y_mm}).second)
                truth.push_back({f.true_x_mm, f.true_y_mm});
            }
            for (const auto* v : {&good, &bad, &truth})
              for (const auto& p : *v) a.x.Add(p.first), a.y.Add(p.second);
            a.x.Pad(0.06, 10);
            a.y.Pad(0.06, 10);
            a.EqualAspect();
            Title(cr, "Track: " + Count(good.size(), "fix", "fixes") + " (ok, excluded)" +
                          (bad.empty() ? "" : ", " + std::to_string(bad.size()) + " flagged") +
                          (truth.empty() ? "" : ", " + Count(truth.size(), "true position", "true positions")));
            Frame(cr, a, "x (mm)", "y (mm)");
            cairo_save(cr);
            a.Clip(cr);
            Colour(cr, kFixColour, 0.45);
            cairo_set_line_width(cr, 0.8);
            for (size_t i = 0; i < good.size(); ++i) {
              if (i == 0) cairo_move_to(cr, a.X(good[i].first), a.Y(good[i].second));
              else cairo_line_to(cr, a.X(good[i].first), a.Y(good[i].second));
            }
            cairo_stroke(cr);
            Colour(cr, kFixColour);
            for (const auto& p : good) {
              cairo_new_sub_path(cr);
              cairo_arc(cr, a.X(p.first), a.Y(p.second), 2.2, 0, 2 * M_PI);
            }
            cairo_fill(cr);
            Colour(cr, kInk);
            cairo_set_line_width(cr, 1.2);
            for (const auto& p : truth) cairo_rectangle(cr, a.X(p.first) - 5, a.Y(p.second) - 5, 10, 10);
            cairo_stroke(cr);
            Colour(cr, kBad);
            for (const auto& p : bad) Cross(cr, a.X(p.first), a.Y(p.second), 3.5);
            cairo_stroke(cr);
            cairo_restore(cr);
            if (good.empty() && bad.empty() && truth.empty()) return NoData(cr, a, "no window has a position");
            std::vector<LegendEntry> legend = {{"fix (ok, excluded)", [](cairo_t* c, double x, double y) {
                                                  Colour(c, kFixColour);
                                                  cairo_arc(c, x, y, 2.5, 0, 2 * M_PI);
                                                  cairo_fill(c);
                                                }}};
            if (!truth.empty())
              legend.push_back({"true position", [](cairo_t* c, double x, double y) {
                                  Colour(c, kInk);
                                  cairo_set_line_width(c, 1.2);
                                  cairo_rectangle(c, x - 4, y - 4, 8, 8);
                                  cairo_stroke(c);
                                }});
            if (!bad.empty())
              legend.push_back({"position flagged (not ok)", [](cairo_t* c, double x, double y) {
                                  Colour(c, kBad);
                                  cairo_set_line_width(c, 1.2);
                                  Cross(c, x, y, 3.5);
                                  cairo_stroke(c);
                                }});
            Legend(cr, a, legend);
          }};
}

Plot ErrorCdfPlot(const ReportData& d) {
  return {"error_cdf", "Fraction of the fixes within each horizontal distance of the window's true position (median and 95 % marked)", kWidth, kHeight, [&d](cairo_t* cr) {
            const std::vector<double> e = SortedErrors(d);
            Axes a = MakeAxes();
            a.x = {0, e.empty() ? 1.0 : std::max(e.back() * 1.05, 1e-3)};
            a.y = {0, 1};
            Title(cr, "Horizontal error CDF: " + Count(e.size(), "fix", "fixes") +
                          (d.skipped_positions ? " (" + Count(d.skipped_positions, "calibration position", "calibration positions") + " left out)" : ""));
            Frame(cr, a, "horizontal error |(x, y) - truth| (mm)", "fraction of fixes");
            if (e.empty()) return NoData(cr, a, "no fix to compare with the truth");
            cairo_save(cr);
            a.Clip(cr);
            Colour(cr, kFixColour);
            cairo_set_line_width(cr, 1.6);
            cairo_move_to(cr, a.X(0), a.Y(0));
            for (size_t i = 0; i < e.size(); ++i) {
              cairo_line_to(cr, a.X(e[i]), a.Y(double(i) / e.size()));
              cairo_line_to(cr, a.X(e[i]), a.Y(double(i + 1) / e.size()));
            }
            cairo_line_to(cr, a.X(a.x.hi), a.Y(1));
            cairo_stroke(cr);
            const double dashes[] = {4, 3};
            for (const auto& [q, name] : {std::pair<double, const char*>{0.5, "median"}, {0.95, "95 %"}}) {
              const double v = Quantile(e, q);
              Colour(cr, kBad);
              cairo_set_line_width(cr, 1.0);
              cairo_set_dash(cr, dashes, 2, 0);
              cairo_move_to(cr, a.X(v), a.Y(0));
              cairo_line_to(cr, a.X(v), a.Y(q));
              cairo_line_to(cr, a.X(0), a.Y(q));
              cairo_stroke(cr);
              cairo_set_dash(cr, nullptr, 0, 0);
              const bool left = a.X(v) > a.left + a.width - 100;  // near the right edge: label left of the line
              Text(cr, a.X(v) + (left ? -4 : 4), a.Y(q) + (left ? -9 : 9), std::string(name) + " " + Format(v, 2) + " mm", kTickSize,
                   left ? 1 : 0, 0.5);
            }
            cairo_restore(cr);
          }};
}

Plot ErrorMapPlot(const ReportData& d) {
  return {"error_map", "Mean horizontal error of the fixes at each true position over the floor; red: windows there without a fix; grey: calibration positions left out", kWidth, kHeight, [&d](cairo_t* cr) {
            struct Cell {
              double x, y, sum = 0;
              size_t n = 0, windows = 0;
              bool skipped = false;
            };
            std::map<size_t, Cell> cells;
            for (const FixPoint& f : d.fixes) {
              if (!f.has_truth) continue;
              Cell& c = cells.emplace(f.true_position, Cell{f.true_x_mm, f.true_y_mm}).first->second;
              ++c.windows;
              c.skipped = f.true_position < d.skipped_positions;
              if (f.has_error) c.sum += f.error_xy_mm, ++c.n;
            }
            double max_mean = 0;
            for (const auto& [p, c] : cells)
              if (c.n) max_mean = std::max(max_mean, c.sum / c.n);
            if (!(max_mean > 0)) max_mean = 1;
            Axes a = MakeAxes(96);
            for (const auto& [p, c] : cells) a.x.Add(c.x), a.y.Add(c.y);
            a.x.Pad(0.12, 50);
            a.y.Pad(0.12, 50);
            a.EqualAspect();
            Title(cr, "Mean horizontal error at each of " + Count(cells.size(), "true position", "true positions"));
            Frame(cr, a, "x (mm)", "y (mm)");
            cairo_save(cr);
            a.Clip(cr);
            for (const auto& [p, c] : cells) {
              const double x = a.X(c.x), y = a.Y(c.y);
              cairo_set_line_width(cr, 1.2);
              if (c.skipped) {
                Colour(cr, {0.55, 0.55, 0.55});
                cairo_arc(cr, x, y, 8, 0, 2 * M_PI);
                cairo_stroke(cr);
                Text(cr, x + 11, y, "calibration", kTickSize, 0, 0.5);
              } else if (c.n == 0) {
                Colour(cr, kBad);
                Cross(cr, x, y, 6);
                cairo_stroke(cr);
                Text(cr, x + 11, y, std::to_string(c.windows) + " no fix", kTickSize, 0, 0.5);
              } else {
                const double mean = c.sum / c.n;
                Colour(cr, Viridis(mean / max_mean));
                cairo_arc(cr, x, y, 9, 0, 2 * M_PI);
                cairo_fill_preserve(cr);
                Colour(cr, kInk);
                cairo_set_line_width(cr, 0.6);
                cairo_stroke(cr);
                Text(cr, x + 12, y, Format(mean, 2), kTickSize, 0, c.n < c.windows ? 1 : 0.5);
                if (c.n < c.windows) {
                  Colour(cr, kBad);
                  Text(cr, x + 12, y, std::to_string(c.windows - c.n) + " no fix", kTickSize * 0.9, 0, 0);
                }
              }
            }
            cairo_restore(cr);
            // The colour bar.
            const double bx = a.left + a.width + 22, bw = 14, by = a.top, bh = a.height;
            for (int i = 0; i < 64; ++i) {
              Colour(cr, Viridis((i + 0.5) / 64));
              cairo_rectangle(cr, bx, by + bh - bh * (i + 1) / 64, bw, bh / 64 + 0.3);
              cairo_fill(cr);
            }
            Colour(cr, kInk);
            cairo_set_line_width(cr, 0.8);
            cairo_rectangle(cr, bx, by, bw, bh);
            cairo_stroke(cr);
            const Ticks t = NiceTicks(0, max_mean, 5);
            for (double v : t.at) {
              const double y = by + bh - v / max_mean * bh;
              cairo_move_to(cr, bx + bw, y);
              cairo_line_to(cr, bx + bw + 3, y);
              cairo_stroke(cr);
              Text(cr, bx + bw + 5, y, Format(v, t.decimals), kTickSize, 0, 0.5);
            }
            Text(cr, bx - 6, by + bh / 2, "mean error (mm)", kTickSize, 0.5, 1, true);
          }};
}

Plot SnrPlot(const ReportData& d) {
  return {"snr", "Broadband SNR of each emitter's impact rows over the run; red crosses: flagged rows (not used)", kWidth, kHeight, [&d](cairo_t* cr) {
            Axes a = MakeAxes(96);
            size_t flagged = 0;
            for (const auto& [id, pts] : d.snr_by_emitter)
              for (const SnrPoint& p : pts) a.x.Add(p.t_s), a.y.Add(p.snr_db), flagged += p.flagged;
            a.x.Pad(0.02, 0.01);
            a.y.Pad(0.08, 1);
            Title(cr, "SNR per emitter over time (" + Count(d.snr_by_emitter.size(), "emitter", "emitters") +
                          (flagged ? ", " + std::to_string(flagged) + " flagged rows" : "") + ")");
            Frame(cr, a, "time (s)", "SNR (dB)");
            cairo_save(cr);
            a.Clip(cr);
            size_t k = 0;
            for (const auto& [id, pts] : d.snr_by_emitter) {
              Colour(cr, kPalette[k++ % 10]);
              cairo_set_line_width(cr, 1.2);
              for (size_t i = 0; i < pts.size(); ++i) {
                if (i == 0) cairo_move_to(cr, a.X(pts[i].t_s), a.Y(pts[i].snr_db));
                else cairo_line_to(cr, a.X(pts[i].t_s), a.Y(pts[i].snr_db));
              }
              cairo_stroke(cr);
            }
            Colour(cr, kBad);
            cairo_set_line_width(cr, 1.0);
            for (const auto& [id, pts] : d.snr_by_emitter)
              for (const SnrPoint& p : pts)
                if (p.flagged) Cross(cr, a.X(p.t_s), a.Y(p.snr_db), 2.5);
            cairo_stroke(cr);
            cairo_restore(cr);
            // Legend right of the area.
            k = 0;
            double y = a.top + 8;
            for (const auto& [id, pts] : d.snr_by_emitter) {
              if (y > a.top + a.height - 10) {
                Colour(cr, kInk);
                Text(cr, a.left + a.width + 12, y, "...", kTickSize, 0, 0.5);
                break;
              }
              Colour(cr, kPalette[k++ % 10]);
              cairo_set_line_width(cr, 2);
              cairo_move_to(cr, a.left + a.width + 10, y);
              cairo_line_to(cr, a.left + a.width + 26, y);
              cairo_stroke(cr);
              Colour(cr, kInk);
              Text(cr, a.left + a.width + 30, y, "emitter " + std::to_string(id), kTickSize, 0, 0.5);
              y += 15;
            }
            if (flagged) {
              Colour(cr, kBad);
              Cross(cr, a.left + a.width + 18, y, 2.5);
              cairo_stroke(cr);
              Colour(cr, kInk);
              Text(cr, a.left + a.width + 30, y, "flagged", kTickSize, 0, 0.5);
            }
          }};
}

Plot StatusPlot(const ReportData& d) {
  return {"status", "Windows by the fixes CSV's status: ok, excluded:ID (fix without those emitters), inconsistent, no_fix, other (another reason)", kWidth, 260, [&d](cairo_t* cr) {
            size_t max = 1;
            for (size_t c : d.status_counts) max = std::max(max, c);
            Title(cr, "Status of " + Count(d.fixes.size(), "window", "windows"));
            const double left = 110, right = kWidth - 70, top = 40, row = 38;
            const Rgb colours[kStatusKinds] = {{0.173, 0.627, 0.173}, {0.737, 0.741, 0.133}, {1.0, 0.498, 0.055},
                                               kBad, {0.498, 0.498, 0.498}};
            for (size_t k = 0; k < kStatusKinds; ++k) {
              const double y = top + row * k;
              Colour(cr, kInk);
              Text(cr, left - 8, y + row / 2, StatusKindName(static_cast<StatusKind>(k)), kLabelSize, 1, 0.5);
              const double w = (right - left) * d.status_counts[k] / max;
              Colour(cr, colours[k]);
              cairo_rectangle(cr, left, y + 6, w, row - 12);
              cairo_fill(cr);
              Colour(cr, kInk);
              Text(cr, left + w + 6, y + row / 2, std::to_string(d.status_counts[k]), kLabelSize, 0, 0.5);
            }
            cairo_set_line_width(cr, 1);
            cairo_move_to(cr, left, top);
            cairo_line_to(cr, left, top + row * kStatusKinds);
            cairo_stroke(cr);
          }};
}

}  // namespace

std::vector<Plot> ReportPlots(const ReportData& data) {
  std::vector<Plot> plots = {TrackPlot(data)};
  if (!data.truth_path.empty()) {
    plots.push_back(ErrorCdfPlot(data));
    plots.push_back(ErrorMapPlot(data));
  }
  if (!data.impacts_path.empty()) plots.push_back(SnrPlot(data));
  plots.push_back(StatusPlot(data));
  return plots;
}

}  // namespace vlp::report
