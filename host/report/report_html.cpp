#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/report/report.h"

namespace vlp::report {
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

constexpr const char* kStyle = R"(body{font-family:"DejaVu Sans",sans-serif;margin:20px auto;max-width:1160px;padding:0 16px;color:#1a1a1a}
.summary{display:flex;flex-wrap:wrap;gap:0 40px;align-items:flex-start}
.plots{display:grid;grid-template-columns:repeat(auto-fit,minmax(460px,1fr));gap:8px 24px}
h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.6em}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:3px 10px;text-align:left}
td.n{text-align:right;font-variant-numeric:tabular-nums}
figure.plot{margin:10px 0}figure.plot svg{width:100%;height:auto;display:block}
figcaption{color:#555;font-size:.9em}code{font-size:.95em}.missing{color:#777})";

void PrepareDirectory(const std::string& dir) {
  struct stat st;
  if (stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw Error(dir, "not a directory (--png-dir)");
    return;
  }
  if (errno != ENOENT || mkdir(dir.c_str(), 0777) != 0)
    throw Error(dir, std::string("cannot create the --png-dir folder: ") + std::strerror(errno));
}

}  // namespace

std::string ReportHtml(const ReportData& d, const std::vector<Plot>& plots) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>vlp report: " +
                  Escape(d.fixes_path) + "</title>\n<style>\n" + kStyle + "\n</style>\n</head>\n<body>\n";
  h += "<h1>vlp report</h1>\n<div class=\"summary\">\n<section>\n<h2>Inputs</h2>\n<table class=\"inputs\">\n";
  h += "<tr><th>fixes</th><td><code>" + Escape(d.fixes_path) + "</code> (" + std::to_string(d.fixes.size()) +
       " windows)</td></tr>\n";
  if (!d.truth_path.empty())
    h += "<tr><th>truth</th><td><code>" + Escape(d.truth_path) + "</code> (" + std::to_string(d.truth_positions) +
         " true positions)</td></tr>\n";
  if (!d.impacts_path.empty()) {
    size_t rows = 0;
    for (const auto& [id, pts] : d.snr_by_emitter) rows += pts.size();
    h += "<tr><th>impacts</th><td><code>" + Escape(d.impacts_path) + "</code> (" + std::to_string(rows) +
         " rows, " + std::to_string(d.snr_by_emitter.size()) + " emitters)</td></tr>\n";
  }
  h += "</table>\n</section>\n";

  h += "<section>\n<h2>Status</h2>\n<table class=\"status\">\n<tr><th>status</th><th>windows</th></tr>\n";
  for (size_t k = 0; k < kStatusKinds; ++k)
    h += std::string("<tr><td>") + StatusKindName(static_cast<StatusKind>(k)) + "</td><td class=\"n\">" +
         std::to_string(d.status_counts[k]) + "</td></tr>\n";
  h += "</table>\n";
  if (!d.other_statuses.empty()) {
    h += "<p>other statuses:</p>\n<table class=\"other\">\n";
    for (const auto& [text, n] : d.other_statuses)
      h += "<tr><td>" + Escape(text) + "</td><td class=\"n\">" + std::to_string(n) + "</td></tr>\n";
    h += "</table>\n";
  }
  h += "</section>\n";

  if (!d.truth_path.empty()) {
    const std::vector<double> e = SortedErrors(d);
    double sum = 0;
    for (double v : e) sum += v;
    h += "<section>\n<h2>Horizontal error</h2>\n<table class=\"accuracy\">\n";
    h += "<tr><th>fixes compared with the truth</th><td class=\"n\">" + std::to_string(e.size()) + "</td></tr>\n";
    if (d.skipped_positions)
      h += "<tr><th>calibration positions left out</th><td class=\"n\">" + std::to_string(d.skipped_positions) +
           "</td></tr>\n";
    if (!e.empty()) {
      h += "<tr><th>mean (mm)</th><td class=\"n\">" + Number(sum / e.size(), 3) + "</td></tr>\n";
      h += "<tr><th>median (mm)</th><td class=\"n\">" + Number(Quantile(e, 0.5), 3) + "</td></tr>\n";
      h += "<tr><th>95 % (mm)</th><td class=\"n\">" + Number(Quantile(e, 0.95), 3) + "</td></tr>\n";
      h += "<tr><th>max (mm)</th><td class=\"n\">" + Number(e.back(), 3) + "</td></tr>\n";
    }
    h += "</table>\n</section>\n";
  }
  h += "</div>\n";

  h += "<h2>Plots</h2>\n<div class=\"plots\">\n";
  for (const Plot& p : plots) {
    h += "<figure class=\"plot\" id=\"" + p.id + "\">\n" + RenderSvg(p) + "\n<figcaption>" + Escape(p.title) +
         "</figcaption>\n</figure>\n";
  }
  h += "</div>\n";
  if (d.truth_path.empty())
    h += "<p class=\"missing\">Error CDF and error map: give <code>--truth truth.csv</code> (from <code>vlp simulate</code>).</p>\n";
  if (d.impacts_path.empty())
    h += "<p class=\"missing\">SNR per emitter: give <code>--impacts impacts.csv</code> (from <code>vlp replay</code> or <code>vlp decode</code>).</p>\n";
  h += "</body>\n</html>\n";
  return h;
}

std::vector<std::string> WriteReport(const ReportOptions& o) {
  std::vector<std::string> inputs = {o.fixes};
  if (!o.truth.empty()) inputs.push_back(o.truth);
  if (!o.impacts.empty()) inputs.push_back(o.impacts);
  OutputFile html(o.out, inputs);
  if (!o.png_dir.empty()) PrepareDirectory(o.png_dir);

  const ReportData data = ReadReportData(o.fixes, o.truth, o.impacts, o.skip_positions);
  const std::vector<Plot> plots = ReportPlots(data);
  std::vector<std::unique_ptr<OutputFile>> pngs;
  if (!o.png_dir.empty()) {
    const std::string dir = o.png_dir.back() == '/' ? o.png_dir : o.png_dir + "/";
    for (const Plot& p : plots) {
      pngs.push_back(std::make_unique<OutputFile>(dir + p.id + ".png", inputs));
      pngs.back()->stream() << RenderPng(p, o.png_scale);
    }
  }
  html.stream() << ReportHtml(data, plots);
  for (auto& png : pngs) png->Commit();
  html.Commit();
  std::vector<std::string> ids;
  for (const Plot& p : plots) ids.push_back(p.id);
  return ids;
}

}  // namespace vlp::report
