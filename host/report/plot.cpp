#include "vlp/report/plot.h"

#include <cairo-ft.h>
#include <cairo-svg.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>

#include "vlp/common/error.h"

namespace vlp::report {
namespace {

// FreeType's library and the face live as long as the process (cairo keeps
// the font face in its caches).
cairo_font_face_t* ReportFontFace() {
  static cairo_font_face_t* const face = [] {
    FT_Library library = nullptr;
    if (FT_Init_FreeType(&library) != 0) throw Error(kFontPath, "cannot initialise FreeType");
    FT_Face ft_face = nullptr;
    if (FT_New_Face(library, kFontPath, 0, &ft_face) != 0)
      throw Error(kFontPath, "cannot load the font (Debian package fonts-dejavu-core)");
    cairo_font_face_t* f = cairo_ft_font_face_create_for_ft_face(ft_face, 0);
    if (cairo_font_face_status(f) != CAIRO_STATUS_SUCCESS)
      throw Error(kFontPath, std::string("cairo: ") + cairo_status_to_string(cairo_font_face_status(f)));
    return f;
  }();
  return face;
}

cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void Check(cairo_status_t status, const Plot& plot, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error("plot '" + plot.id + "'", std::string(what) + ": " + cairo_status_to_string(status));
}

void Draw(cairo_surface_t* surface, const Plot& plot, double scale) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  try {
    plot.draw(cr);
  } catch (...) {
    cairo_destroy(cr);
    throw;
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  Check(status, plot, "drawing");
}

// Every id="X" becomes id="P-X", and "#X" in href="#X" / url(#X) follows.
std::string PrefixIds(const std::string& svg, const std::string& prefix) {
  std::string out;
  out.reserve(svg.size() + svg.size() / 8);
  static const char* const kMarks[] = {"id=\"", "href=\"#", "url(#"};
  for (size_t i = 0; i < svg.size();) {
    bool matched = false;
    for (const char* mark : kMarks) {
      const size_t n = std::char_traits<char>::length(mark);
      if (svg.compare(i, n, mark) == 0) {
        out.append(mark, n);
        out += prefix;
        i += n;
        matched = true;
        break;
      }
    }
    if (!matched) out += svg[i++];
  }
  return out;
}

}  // namespace

void UseReportFont(cairo_t* cr, double size) {
  cairo_set_font_face(cr, ReportFontFace());
  cairo_set_font_size(cr, size);
}

std::string RenderSvg(const Plot& plot) {
  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(AppendBytes, &svg, plot.width, plot.height);
  Check(cairo_surface_status(surface), plot, "SVG surface");
  try {
    Draw(surface, plot, 1.0);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  Check(status, plot, "SVG output");
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) throw Error("plot '" + plot.id + "'", "cairo wrote no <svg> element");
  return PrefixIds(svg.substr(start), plot.id + "-");
}

std::string RenderPng(const Plot& plot, double scale) {
  const int w = static_cast<int>(std::lround(plot.width * scale)), h = static_cast<int>(std::lround(plot.height * scale));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  Check(cairo_surface_status(surface), plot, "image surface");
  std::string png;
  try {
    Draw(surface, plot, scale);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, AppendBytes, &png);
  cairo_surface_destroy(surface);
  Check(status, plot, "PNG output");
  return png;
}

}  // namespace vlp::report
