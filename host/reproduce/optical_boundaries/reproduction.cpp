#include "reproduction.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>
#include <vector>

#include "proximity_error.h"
#include "vlp/boundaries/packet_link.h"
#include "vlp/boundaries/threshold_angle.h"
#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/progress.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::reproduce::optical_boundaries {
namespace {

constexpr double kRoomMm = 5000;  // Section 2: 5 m x 5 m x 3.5 m
using vlp::geometry::kRadiansPerDegree;

std::string Format(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}


std::map<std::string, double> ReadHeadline(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const size_t q = t.Column("quantity"), v = t.Column("value");
  std::map<std::string, double> out;
  for (size_t r = 0; r < t.num_rows(); ++r) out[t.Text(r, q)] = t.Number(r, v);
  return out;
}

struct Layout {
  int nx, ny;
  const char* paper_key;  // headline quantity, or nullptr
  const char* note;
};

// The paper's progression replaces each LED by four: 1, 2, 8, 32, 128, ...
// Its Section 5.2 calls the fourth step "16 LEDs", its conclusions "32 LEDs"
// (230.99 mm); 4x4 is listed too. 2^10 = 1024 is not in the progression:
// the 32x32 grid is our assumption.
const Layout kLayouts[] = {
    {1, 1, "mlem_min_error_1_led", ""},
    {2, 1, "mlem_min_error_2_leds", ""},
    {4, 2, "mlem_min_error_8_leds", ""},
    {4, 4, nullptr, "not in the progression; the paper's '16 LEDs' value is the 32-LED one"},
    {8, 4, "mlem_min_error_16_leds", "the paper's Section 5.2 says 16 LEDs and its conclusions 32"},
    {16, 8, nullptr, ""},
    {32, 16, nullptr, ""},
    {32, 32, "mlem_min_error_1024_leds", "layout not given (1024 is not in the x4 progression): 32 x 32 assumed"},
    {64, 16, nullptr, "another 1024-LED layout (for the spread)"},
};

}  // namespace

void RunReproduction(const ReproductionOptions& o) {
  if (o.points < 1) throw Error("--points", "must be >= 1");
  if (!(o.radius_step_mm > 0 && o.radius_step_mm <= 1000)) throw Error("--radius-step-mm", "must be in (0, 1000]");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string reference = o.reference_dir + "/seed002_headline_numbers.csv";
  const std::vector<std::string> inputs{reference};
  CreateOutputDir(o.out_dir, inputs);
  auto open_out = [&](const std::string& path) { return std::make_unique<OutputFile>(path, inputs); };
  const std::map<std::string, double> paper = ReadHeadline(reference);
  auto paper_value = [&](const std::string& key) {
    const auto it = paper.find(key);
    return it == paper.end() ? NAN : it->second;
  };
  const std::string dir = o.out_dir + "/";

  struct HeadlineRow {
    std::string quantity;
    double ours;
    std::string status;
  };
  std::vector<HeadlineRow> headline;

  // Section 5.1: Q = (v_n - v_f) / (sigma_n + sigma_f), sigma_t^2 = (R Pr)^2 / Q^2, SNR = Q^2.
  const double q = boundaries::QFactor(4.575, 0.28128, 0.175);
  const double noise = boundaries::NoiseVarianceFromQFactor(q, 1.0, 10.23e-6);
  const double snr_db = 10 * std::log10(q * q);
  headline.push_back({"receiver_noise_variance", noise, "reproduced (Table 4 with eqs. 6-10)"});
  headline.push_back({"snr_at_1m_on_axis", snr_db, "reproduced (eq. 4 at Table 4's point)"});

  // Section 5.2: Algorithm 1.
  auto f = open_out(dir + "seed002_section52_mlem.csv");
  f->Printf("leds,layout,min_error_mm,best_beam_radius_mm,paper_min_error_mm,ours_over_paper,note\n");
  struct MlemRow {
    Layout layout;
    ErrorCurve curve;
  };
  std::vector<MlemRow> mlem;
  Progress progress("reproduce optical-boundaries", std::size(kLayouts), "layouts");
  for (const Layout& l : kLayouts) {
    progress.Update(mlem.size());
    const ErrorCurve c = ProximityError(GridLayout(l.nx, l.ny, kRoomMm, kRoomMm), kRoomMm, kRoomMm, o.points,
                                        o.radius_step_mm, kRoomMm, o.seed);
    mlem.push_back({l, c});
    const double p = l.paper_key ? paper_value(l.paper_key) : NAN;
    if (std::string(l.note).find(',') != std::string::npos) throw Error(dir + "seed002_section52_mlem.csv", "a note with a comma");
    f->Printf("%d,%dx%d,%.2f,%.0f,%.2f,%.3f,%s\n", l.nx * l.ny, l.nx, l.ny, c.min_error_mm, c.best_radius_mm, p,
                 c.min_error_mm / p, l.note);
    if (l.paper_key) {
      const std::string grid = std::to_string(l.nx) + "x" + std::to_string(l.ny) + " grid";
      const bool close = std::fabs(c.min_error_mm / p - 1) <= 0.02;
      headline.push_back({l.paper_key, c.min_error_mm,
                          close ? "reproduced (Algorithm 1 on a " + grid + ")"
                                : "differs (Algorithm 1 on a " + grid + "; " + l.note + ")"});
    }
  }
  f->Commit();
  progress.Update(mlem.size());
  progress.Finish();

  // Sections 5.4-5.6: eqs. 9-13 for the paper's link, for the record.
  struct AngleRow {
    double height_m;
    int bits;
    double angle_deg;
  };
  std::vector<AngleRow> angles;
  for (double h : {1.0, 3.0}) {
    for (int bits : {4, 12}) {
      const double phi = boundaries::ThresholdAngle(boundaries::PaperTableTwoLink(noise, h), boundaries::RequiredSnr(0.8, bits));
      angles.push_back({h, bits, phi / kRadiansPerDegree});
    }
  }
  const std::string why = "Figs. 10-16 scale the SNR with the BPC pulse duration L by a model the text does not give";
  for (const auto& [key, value] : paper) {
    if (key.rfind("threshold_angle_", 0) == 0) {
      const int bits = key.find("4bit") != std::string::npos ? 4 : 12;
      headline.push_back({key, angles[bits == 4 ? 0 : 1].angle_deg, "not comparable: " + why});
    } else if (key.rfind("apt_", 0) == 0) {
      headline.push_back({key, NAN, "not reproduced: " + why});
    }
  }

  f = open_out(dir + "seed002_headline.csv");
  f->Printf("quantity,paper,ours,ours_over_paper,status\n");
  for (const auto& r : headline) {
    if (r.status.find(',') != std::string::npos) throw Error(dir + "seed002_headline.csv", "a status with a comma");
    const double p = paper_value(r.quantity);
    f->Printf("%s,%.6g,%.6g,%.4f,%s\n", r.quantity.c_str(), p, r.ours, r.ours / p, r.status.c_str());
  }
  f->Commit();

  f = open_out(dir + "summary.md");
  f->Printf("# seed002 reproduction: optical boundaries for LED-based IPS\n\n");
  f->Printf(
               "Room 5 m x 5 m (Section 2). Algorithm 1 with %d random points per beam radius (the paper: 100 000), "
               "radii %.0f ... 5000 mm in steps of %g mm, seed %llu; a covered point is placed at the centroid of the "
               "LEDs whose beam covers it, an uncovered one at the room's centre. Wall time %.1f s.\n\n",
               o.points, o.radius_step_mm, o.radius_step_mm, static_cast<unsigned long long>(o.seed),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  f->Printf("## Section 5.1: receiver noise (Table 4, eqs. 6-10)\n\n| quantity | ours | paper | ours/paper |\n"
                  "|---|---|---|---|\n");
  f->Printf("| noise variance (V^2) | %.4g | %.4g | %.3f |\n", noise, paper_value("receiver_noise_variance"),
               noise / paper_value("receiver_noise_variance"));
  f->Printf("| SNR at 1 m on axis (dB) | %.2f | %.2f | %.3f |\n\n", snr_db, paper_value("snr_at_1m_on_axis"),
               snr_db / paper_value("snr_at_1m_on_axis"));
  f->Printf("## Section 5.2: minimum positioning error of overlap-based proximity (Algorithm 1)\n\n"
                  "| LEDs | layout | min error (mm) | best beam radius (mm) | paper (mm) | ours/paper | note |\n"
                  "|---|---|---|---|---|---|---|\n");
  for (const auto& r : mlem) {
    const double p = r.layout.paper_key ? paper_value(r.layout.paper_key) : NAN;
    f->Printf("| %d | %dx%d | %.1f | %.0f | %s | %s | %s |\n", r.layout.nx * r.layout.ny, r.layout.nx,
                 r.layout.ny, r.curve.min_error_mm, r.curve.best_radius_mm, Format("%g", p).c_str(),
                 Format("%.3f", r.curve.min_error_mm / p).c_str(), r.layout.note);
  }
  f->Printf("\nOne LED: the mean distance from the centre of a 5 m square, 5000 (sqrt 2 + ln(1 + sqrt 2)) / 6 = "
                  "1913.0 mm in closed form.\n\n");
  f->Printf("## Sections 5.4-5.6: threshold angles and positioning times\n\n"
                  "Threshold angle by eqs. 9-13 (`vlp boundaries`) for LED2 and the PD of Table 2 with the noise above, "
                  "PDR 0.8, level receiver:\n\n| h (m) | packet bits | threshold angle (deg) |\n|---|---|---|\n");
  for (const auto& a : angles) {
    f->Printf("| %.0f | %d | %s |\n", a.height_m, a.bits,
                 std::isnan(a.angle_deg) ? "none (SNR below the need on axis)" : Format("%.2f", a.angle_deg).c_str());
  }
  f->Printf(
               "\nThe paper's 62 deg (500 us) and 60 / 64 deg (600 us; 12 / 4 bits) and its average positioning times "
               "come from BER-vs-angle curves for BPC pulse durations L (Figs. 10-16). The text does not give how L "
               "enters the SNR (energy per bit, the receiver's filter and AGC), so those numbers are not recomputed: "
               "with eqs. 9-13 as printed the 4- and 12-bit angles at one link differ by about 3 deg (the paper: 4), "
               "and at 3 m the link as given has no footprint for 12-bit packets at PDR 0.8.\n");
  f->Commit();
  std::printf("wrote %ssummary.md\n", dir.c_str());
}

}  // namespace vlp::reproduce::optical_boundaries
