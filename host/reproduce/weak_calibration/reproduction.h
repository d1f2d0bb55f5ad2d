// `vlp reproduce weak-calibration`: the weak-calibration paper's Tables 2-7 and
// Figure 7 recomputed in simulation, plus the Ceres / GA / formal comparison.
#pragma once

#include <string>

namespace vlp::reproduce::weak_calibration {

struct ReproductionOptions {
  int runs = 100;
  std::string out_dir;
  std::string reference_dir;  // folder with seed003_*.csv of the paper (for ratios)
  std::string ga_script;      // tools/ga_peer/ga_calibrate.py; empty = skip the GA peer
  int ga_max_generations = 0; // 0 = 100 x nvars
  std::string plot_script;    // plot_cdf.py; empty = no plot
  unsigned seed = 3;
  int starts = 4;           // multi-start count of each weak calibration
  int timing_repeats = 5;   // repeats of the timed Ceres calibration (peers)
  double impact_sigma_um = 8.0;
  double psd_pincushion_per_mm2 = 1.0e-3;
};

// Writes the CSVs, summary.md and the CDF plot into out_dir; prints the summary path.
void RunReproduction(const ReproductionOptions& options);

}  // namespace vlp::reproduce::weak_calibration
