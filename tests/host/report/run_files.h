#pragma once
// A small run for the report tests, written by the project's own writers
// (locate::FixCsvLine, sim::WriteTruthCsv, rows::ImpactRowWriter): 3 true
// positions x 4 windows. Window w's fix is off its truth by (w % 4) + 1 mm in
// x; windows 5 and 10 have no fix (`no_fix`, empty pose fields; in the older
// form nan and the reason as status), window 2 is `excluded:3`, window 9 is
// `inconsistent` with its position.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_path.h"
#include "vlp/locate/locate_file.h"
#include "vlp/rows/impact_row_codec.h"
#include "vlp/sim/simulator.h"

namespace vlp::report::test_files {

inline constexpr int kWindows = 12, kPositions = 3, kEmitters = 4;

inline double TrueX(int w) { return (w / 4) * 500.0; }
inline double TrueY(int) { return 250.0; }

struct RunFiles {
  std::string fixes, truth, impacts;
};

// The integrity form is what locate::FixCsvLine writes today; the older form
// (before the integrity statuses: no `quality`/`detail`, nan poses, the
// reason as status) is derived from it by dropping those two columns.
inline std::string FixesCsv(bool integrity_form) {
  std::vector<std::string> lines{locate::FixesCsvHeader()};
  for (int w = 0; w < kWindows; ++w) {
    locate::WindowFix f{static_cast<uint32_t>(w), w * 0.01, {}, {}};
    const bool no_fix = w == 5 || w == 10;
    f.fix.ok = !no_fix;
    f.fix.pose = {TrueX(w) + (w % 4) + 1, TrueY(w), 100, 0, 0, 0};
    f.fix.emitters_used = 4;
    f.fix.residual_um = 3;
    f.fix.quality = 80;
    f.verdict = w == 9 ? locate::Verdict::kInconsistent : locate::Verdict::kOk;
    if (w == 2) {
      f.off_psd = {3};
      f.verdict = locate::Verdict::kExcluded;
    }
    if (no_fix) {
      f.verdict = locate::Verdict::kNoFix;
      f.fix.quality = 0;
      f.fix.error = f.detail = w == 5 ? "too few emitters (1)" : "fewer than 2 emitters";
    }
    lines.push_back(locate::FixCsvLine(f));
  }
  if (!integrity_form) {
    // Drop `quality` and `detail`; a window without a fix: nan pose, its reason as status.
    const auto split = [](const std::string& line) {
      std::vector<std::string> fields;
      std::stringstream in(line.substr(0, line.size() - 1));
      for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
      if (!line.empty() && line[line.size() - 2] == ',') fields.emplace_back();
      return fields;
    };
    const std::vector<std::string> header = split(lines[0]);
    size_t status = 0;
    while (header[status] != "status") ++status;
    for (std::string& line : lines) {
      std::vector<std::string> fields = split(line), kept;
      const bool without = fields[status] == "no_fix";
      for (size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "quality" || header[c] == "detail") continue;
        std::string v = fields[c];
        if (without && header[c] == "status") v = "too few emitters (1)";
        else if (without && v.empty()) v = "nan";
        kept.push_back(v);
      }
      line.clear();
      for (const std::string& v : kept) line += (line.empty() ? "" : ",") + v;
      line += "\n";
    }
  }
  std::string csv;
  for (const std::string& line : lines) csv += line;
  return csv;
}

inline std::string TruthCsv() {
  std::vector<sim::TruthRow> rows;
  for (int w = 0; w < kWindows; ++w)
    for (int e = 1; e <= kEmitters; ++e) {
      sim::TruthRow r;
      r.window = w;
      r.t_s = w * 0.01;
      r.emitter = e;
      r.pose = {TrueX(w), TrueY(w), 100, 0, 0, 0};
      rows.push_back(r);
    }
  std::ostringstream out;
  sim::WriteTruthCsv(out, rows);
  return out.str();
}

inline std::string ImpactsCsv() {
  std::ostringstream out;
  rows::ImpactRowWriter writer(out, rows::Format::kCsv, rows::kImpactColumns);
  writer.Header();
  for (int w = 0; w < kWindows; ++w)
    for (int e = 1; e <= kEmitters; ++e) {
      rows::ImpactRow r;
      r.window = w;
      r.t_ns = static_cast<uint64_t>(w) * 10000000u;
      r.emitter = static_cast<uint16_t>(e);
      r.x_nm = 100000 * e;
      r.snr_cb = static_cast<int16_t>(2500 + 100 * e + 10 * w);
      r.flags = (w == 7 && e == 2) ? 1 : 0;
      writer.Write(r);
    }
  return out.str();
}

inline RunFiles WriteRun(const std::string& name, bool integrity_form = false) {
  return {test_support::WriteTempFile(name + "_fixes.csv", FixesCsv(integrity_form)),
          test_support::WriteTempFile(name + "_truth.csv", TruthCsv()),
          test_support::WriteTempFile(name + "_impacts.csv", ImpactsCsv())};
}

// PNG: the signature, then IHDR's width and height (big-endian). False if not a PNG.
inline bool PngSize(const std::string& bytes, unsigned* width, unsigned* height) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33 || bytes.compare(0, 8, kSignature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](size_t at) {
    return (unsigned(uint8_t(bytes[at])) << 24) | (unsigned(uint8_t(bytes[at + 1])) << 16) |
           (unsigned(uint8_t(bytes[at + 2])) << 8) | unsigned(uint8_t(bytes[at + 3]));
  };
  *width = be32(16);
  *height = be32(20);
  return true;
}

// Occurrences of `needle` in `text`.
inline size_t CountOf(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

}  // namespace vlp::report::test_files
