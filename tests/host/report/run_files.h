#pragma once
// A small run for the report tests, written by the project's own writers
// (locate::FixCsvLine, sim::WriteTruthCsv, rows::ImpactRowWriter): 3 true
// positions x 4 windows. Window w's fix is off its truth by (w % 4) + 1 mm in
// x; window 5 has no fix (today's form: nan pose, a reason as status), window
// 2 is `excluded:3`, window 9 is `inconsistent` with its position, and in
// the integrity form (`quality`, `detail` columns, empty pose fields)
// window 10 is `no_fix`.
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

inline std::string FixesCsv(bool integrity_form) {
  std::string csv;
  std::string header = locate::FixesCsvHeader();
  if (integrity_form) header.insert(header.size() - 1, ",quality,detail");
  csv += header;
  for (int w = 0; w < kWindows; ++w) {
    locate::WindowFix f{static_cast<uint32_t>(w), w * 0.01, {}, {}};
    f.fix.ok = w != 5 && w != 10;
    f.fix.pose = {TrueX(w) + (w % 4) + 1, TrueY(w), 100, 0, 0, 0};
    f.fix.emitters_used = 4;
    f.fix.residual_um = 3;
    if (!f.fix.ok) {
      f.fix.error = "too few emitters (1)";
      f.fix.pose = {NAN, NAN, NAN, NAN, NAN, NAN};
    }
    if (w == 2) f.off_psd = {3};
    std::string line = locate::FixCsvLine(f);
    if (w == 9) line = line.substr(0, line.rfind(',')) + ",inconsistent\n";
    if (integrity_form) {
      if (w == 10) {
        line = std::to_string(w) + ",0.100000,,,,,,,0,,,,,,no_fix";
      } else {
        line.pop_back();
      }
      line += w == 10 ? ",0,fewer than 2 emitters\n" : ",80,\n";
    }
    csv += line;
  }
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
