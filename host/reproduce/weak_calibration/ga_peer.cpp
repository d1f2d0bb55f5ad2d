#include "ga_peer.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::reproduce::weak_calibration {

GaPeerResult RunGaPeer(const WeakInputs& in, const std::string& script, const std::string& work_dir,
                       const std::vector<std::string>& run_inputs, unsigned seed, int max_generations) {
  if (in.site.emitters.size() != 2) throw Error(script, "the GA peer handles exactly two emitters");
  const std::string input = work_dir + "/ga_input.txt", output = work_dir + "/ga_output.txt";
  {
    // An OutputFile: a failed write is an error, not a truncated input for the script.
    OutputFile file(input, run_inputs);
    std::ostream& f = file.stream();
    f.precision(17);
    const auto& s = in.site;
    const double mb = s.misalignment_bound_deg * geometry::kRadiansPerDegree;
    f << "lower";
    for (const auto& e : s.emitters)
      for (int k = 0; k < 3; ++k) f << ' ' << e.xyz_mm[k] - e.tolerance_mm;
    f << ' ' << -mb << ' ' << -mb << ' ' << -mb << ' ' << s.f_min_mm << ' ' << -s.center_bound_mm << ' '
      << -s.center_bound_mm << ' ' << -s.k1_bound_per_mm2 << "\nupper";
    for (const auto& e : s.emitters)
      for (int k = 0; k < 3; ++k) f << ' ' << e.xyz_mm[k] + e.tolerance_mm;
    f << ' ' << mb << ' ' << mb << ' ' << mb << ' ' << s.f_max_mm << ' ' << s.center_bound_mm << ' '
      << s.center_bound_mm << ' ' << s.k1_bound_per_mm2 << "\n";
    for (size_t n = 0; n < in.positions.size(); ++n) {
      const auto& p = in.positions[n];
      f << "pose " << p.x_mm << ' ' << p.y_mm << ' ' << p.z_mm << ' ' << p.yaw_deg << "\n";
      for (const auto& i : p.impacts)
        f << "impact " << n << ' ' << (i.emitter == s.emitters[0].id ? 0 : 1) << ' ' << i.x_mm << ' ' << i.y_mm
          << "\n";
    }
    file.Commit();
  }
  const std::string command = "/usr/bin/python3 '" + script + "' '" + input + "' '" + output + "' --seed " +
                              std::to_string(seed) + " --max-generations " + std::to_string(max_generations);
  if (std::system(command.c_str()) != 0) throw Error(script, "GA peer failed (is python3-deap installed?)");
  std::ifstream f(output);
  if (!f) throw Error(output, "GA peer wrote no output");
  double v[13];
  int seen = 0;
  GaPeerResult r;
  std::string kind;
  while (f >> kind) {
    if (kind == "param") {
      int i;
      f >> i >> v[i];
      ++seen;
    } else if (kind == "fitness_mm") {
      f >> r.fitness_mm;
    } else if (kind == "generations") {
      f >> r.generations;
    } else if (kind == "wall_s") {
      f >> r.wall_s;
    } else {
      throw Error(output, "unexpected entry '" + kind + "'");
    }
  }
  if (seen != 13) throw Error(output, "expected 13 parameters, got " + std::to_string(seen));
  calib::Calibration& c = r.calibration;
  for (int e = 0; e < 2; ++e) c.emitters.push_back({in.site.emitters[e].id, {v[3 * e], v[3 * e + 1], v[3 * e + 2]}});
  c.misalignment = {v[6], v[7], v[8]};
  c.intrinsics = {v[9], v[10], v[11], v[12], 0.0};
  double z = 0;
  for (const auto& p : in.positions) z += p.z_mm;
  c.plane_z_mm = z / in.positions.size();
  c.impact_sigma_mm = in.site.impact_sigma_mm;
  return r;
}

}  // namespace vlp::reproduce::weak_calibration
