// A plot of `vlp report`: one drawing routine (cairo), rendered both as SVG
// (inlined in the report page) and as PNG (--png-dir, for papers). Text is
// DejaVu Sans (Debian's fonts-dejavu-core), loaded from its file through
// FreeType, so every machine draws the same glyphs; the SVG carries them as
// paths (no font needed to view it).
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

namespace vlp::report {

// The font file (fonts-dejavu-core).
inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Plot {
  std::string id;     // HTML id and PNG file stem: "track", "error_cdf", ...
  std::string title;  // the figure's caption
  double width = 640, height = 420;  // user units: SVG pt, PNG pixels at scale 1
  std::function<void(cairo_t*)> draw;  // draws into [0, width] x [0, height]
};

// Selects DejaVu Sans at `size` on cr; throws vlp::Error naming kFontPath if
// the font cannot be loaded.
void UseReportFont(cairo_t* cr, double size);

// The plot as an SVG document (no XML declaration, ready to inline), its ids
// and references to them prefixed with "<id>-" so several plots share one page.
std::string RenderSvg(const Plot& plot);
// The plot as PNG bytes, width*scale x height*scale pixels, white background.
std::string RenderPng(const Plot& plot, double scale);

}  // namespace vlp::report
