// `vlp boundaries`: the threshold angle of an LED's footprint for a receiver
// (optical-boundaries paper, eqs. 1-13 and 22), per packet size and tilt,
// against the LED's half and full angles.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "vlp/boundaries/packet_link.h"
#include "vlp/boundaries/threshold_angle.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/number_format.h"
#include "vlp/common/output_table.h"
#include "vlp/geometry/angle_units.h"

namespace {

using vlp::geometry::kRadiansPerDegree;

struct BoundariesArgs {
  double half_angle_deg = 0, power_w = 0, area_m2 = 0, height_m = 0;
  double responsivity = 1, index = 0, fov_deg = 90;
  double noise_variance = NAN;
  std::vector<double> q_factor;  // v_on - v_off, sigma_on, sigma_off, Pr
  double min_pdr = 0.8;
  std::vector<int> packet_bits{12};
  std::vector<double> tilt_deg{0};
  double min_snr_db = NAN;
  double gain_db = 0;
  vlp::TableFormat format = vlp::TableFormat::kText;
};

double NoiseVariance(const BoundariesArgs& a) {
  if (!std::isnan(a.noise_variance)) {
    if (!(a.noise_variance > 0)) throw vlp::Error("--noise-variance", "must be > 0");
    return a.noise_variance;
  }
  const double q = vlp::boundaries::QFactor(a.q_factor[0], a.q_factor[1], a.q_factor[2]);
  if (!(q > 0) || !(a.q_factor[3] > 0)) throw vlp::Error("--q-factor", "needs v_on - v_off > 0, sigmas >= 0, Pr > 0");
  return vlp::boundaries::NoiseVarianceFromQFactor(q, a.responsivity, a.q_factor[3]);
}

void Run(const BoundariesArgs& a) {
  for (const auto& [name, v] : {std::pair{"--half-angle-deg", a.half_angle_deg}, {"--power-w", a.power_w},
                                {"--area-m2", a.area_m2}, {"--height-m", a.height_m},
                                {"--responsivity", a.responsivity}, {"--fov-deg", a.fov_deg}}) {
    if (!(v > 0) || !std::isfinite(v)) throw vlp::Error(name, "must be a finite number > 0");
  }
  if (a.half_angle_deg >= 90 || a.fov_deg > 90) throw vlp::Error("--half-angle-deg/--fov-deg", "must be below 90 deg");
  if (!(a.min_pdr > 0 && a.min_pdr < 1)) throw vlp::Error("--min-pdr", "must be in (0, 1)");
  for (int b : a.packet_bits) {
    if (b < 1) throw vlp::Error("--packet-bits", "must be >= 1");
  }
  vlp::boundaries::LinkBudget link;
  link.half_power_angle_rad = a.half_angle_deg * kRadiansPerDegree;
  link.transmit_power_w = a.power_w;
  link.detector_area_m2 = a.area_m2;
  link.responsivity = a.responsivity;
  link.concentrator_index = a.index;
  link.field_of_view_rad = a.fov_deg * kRadiansPerDegree;
  link.noise_variance = NoiseVariance(a);
  link.height_m = a.height_m;
  const double gain = std::pow(10.0, a.gain_db / 10.0);
  const double snr_on_axis_db = 10 * std::log10(LinkSnr(link, 0.0));
  const double full_angle_radius_m = FootprintRadius(link, 2 * a.half_angle_deg * kRadiansPerDegree);

  // One table for csv and json; the text format prints the same rows aligned.
  vlp::OutputTable table({{"packet_bits", 0},
                          {"tilt_deg", 1},
                          {"required_snr_db", 2},
                          {"threshold_angle_deg", 2},
                          {"footprint_radius_m", 3}});
  table.AddField("noise_variance", link.noise_variance, -1);
  table.AddField("snr_on_axis_db", snr_on_axis_db, 2);
  table.AddField("receiver_gain_db", a.gain_db, 2);
  table.AddField("half_angle_deg", a.half_angle_deg, 1);
  table.AddField("full_angle_deg", 2 * a.half_angle_deg, 1);
  table.AddField("full_angle_footprint_radius_m", full_angle_radius_m, 3);
  struct Row {
    std::string bits;
    double required;
  };
  std::vector<Row> rows;
  if (!std::isnan(a.min_snr_db)) {
    rows.push_back({"-", std::pow(10.0, a.min_snr_db / 10.0)});
  } else {
    for (int b : a.packet_bits) rows.push_back({std::to_string(b), vlp::boundaries::RequiredSnr(a.min_pdr, b)});
  }
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line,
                "noise variance %.3g, SNR on axis %.2f dB (+ %.2f dB receiver gain), half angle %.1f deg, "
                "full angle %.1f deg (footprint radius %.3f m)\n",
                link.noise_variance, snr_on_axis_db, a.gain_db, a.half_angle_deg, 2 * a.half_angle_deg,
                full_angle_radius_m);
  text += line;
  std::snprintf(line, sizeof line, "%-12s %-9s %-15s %-20s %s\n", "packet_bits", "tilt_deg", "required_snr_db",
                "threshold_angle_deg", "footprint_radius_m");
  text += line;
  for (const Row& r : rows) {
    for (double tilt : a.tilt_deg) {
      // The receiver's gain lowers what the link itself must deliver.
      const double phi = ThresholdAngle(link, r.required / gain, tilt * kRadiansPerDegree);
      const double required_db = 10 * std::log10(r.required);
      // No threshold angle (the link never delivers): NaN, "none" in the text table.
      const double angle_deg = std::isnan(phi) ? NAN : phi / kRadiansPerDegree;
      const double radius_m = std::isnan(phi) ? 0 : FootprintRadius(link, phi);
      if (r.bits == "-") table.AddRow({NAN, tilt, required_db, angle_deg, radius_m});
      else table.AddRow({std::stod(r.bits), tilt, required_db, angle_deg, radius_m});
      std::snprintf(line, sizeof line, "%-12s %-9.1f %-15.2f ", r.bits.c_str(), tilt, required_db);
      text += line;
      if (std::isnan(phi)) std::snprintf(line, sizeof line, "%-20s %s\n", "none", "0");
      else std::snprintf(line, sizeof line, "%-20.2f %.3f\n", angle_deg, radius_m);
      text += line;
    }
  }
  if (a.format == vlp::TableFormat::kText) std::fputs(vlp::WithoutNegativeZeros(text).c_str(), stdout);
  else table.Write(a.format, std::cout);
}

const vlp::CommandRegistrar kRegistrar("boundaries", [](CLI::App& app) {
  auto args = std::make_shared<BoundariesArgs>();
  auto* sub = app.add_subcommand(
      "boundaries",
      "Threshold angle of an LED's footprint (optical-boundaries paper, eqs. 1-13, 22): the largest\n"
      "irradiance angle at which a receiver h below the LED still meets the packet delivery ratio\n"
      "(or SNR) it needs. Feed it to `vlp locate --max-incidence-deg` for a level receiver.");
  using namespace vlp::cli;
  sub->add_option("--half-angle-deg", args->half_angle_deg, "LED half-power angle Phi_1/2")
      ->required()
      ->check(InRange(0, 90, true, true));
  sub->add_option("--power-w", args->power_w, "LED optical power P_t (W)")->required()->check(Positive());
  sub->add_option("--area-m2", args->area_m2, "detector (or lens aperture) area A (m^2)")
      ->required()
      ->check(Positive());
  sub->add_option("--height-m", args->height_m, "vertical distance h from the LED to the receiver plane (m)")
      ->required()
      ->check(Positive());
  sub->add_option("--responsivity", args->responsivity, "R (A/W or V/W)")->check(Positive());
  sub->add_option("--index", args->index, "concentrator refractive index n (g = n^2/sin^2 FOV); 0: none")
      ->check(NonNegative());
  sub->add_option("--fov-deg", args->fov_deg, "receiver field of view psi_c")->check(InRange(0, 90, true));
  auto* noise = sub->add_option("--noise-variance", args->noise_variance,
                                "total receiver noise sigma_t^2 (or --q-factor)")
                    ->check(Positive())
                    ->default_str("");
  sub->add_option("--q-factor", args->q_factor,
                  "noise from an OOK measurement: v_on-v_off,sigma_on,sigma_off,Pr (eqs. 6-10)")
      ->delimiter(',')
      ->expected(4)
      ->check(Finite())
      ->default_str("")
      ->excludes(noise);
  sub->add_option("--min-pdr", args->min_pdr, "packet delivery ratio to keep")->check(InRange(0, 1, true, true));
  auto* bits = sub->add_option("--packet-bits", args->packet_bits, "bits per packet (a list)")
                   ->delimiter(',')
                   ->check(Count(1));
  sub->add_option("--tilt-deg", args->tilt_deg, "receiver tilt away from the LED (a list)")
      ->delimiter(',')
      ->check(InRange(-90, 90));
  sub->add_option("--min-snr-db", args->min_snr_db, "an SNR to keep instead of a delivery ratio")
      ->excludes(bits)
      ->check(Finite())
      ->default_str("");
  sub->add_option("--gain-db", args->gain_db, "receiver SNR gain over the link's (integration)")->check(Finite());
  vlp::AddTableFormatOption(sub, &args->format);
  sub->callback([args] {
    if (std::isnan(args->noise_variance) && args->q_factor.empty())
      throw vlp::Error("vlp boundaries", "give the noise: --noise-variance or --q-factor");
    Run(*args);
    vlp::FlushStdout();
  });
});

}  // namespace
