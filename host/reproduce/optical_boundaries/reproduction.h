// `vlp reproduce optical-boundaries`: the optical-boundaries paper's numbers that its
// text determines, recomputed and compared with
// reference/seed002_headline_numbers.csv: the receiver noise of Table 4
// (Section 5.1) and the proximity positioning error of Algorithm 1
// (Section 5.2). The threshold angles and positioning times of Sections
// 5.4-5.6 are printed by our eqs. 9-13 and marked as not comparable (the
// pulse-duration model behind them is not given).
#pragma once

#include <cstdint>
#include <string>

namespace vlp::reproduce::optical_boundaries {

struct ReproductionOptions {
  std::string out_dir;
  std::string reference_dir;  // folder with seed002_headline_numbers.csv
  int points = 100000;        // Algorithm 1's iterations per beam radius
  double radius_step_mm = 1;  // Algorithm 1: br <- br + 1
  uint64_t seed = 2;
};

// Writes seed002_section52_mlem.csv, seed002_headline.csv and summary.md
// into out_dir; prints the summary's path.
void RunReproduction(const ReproductionOptions& options);

}  // namespace vlp::reproduce::optical_boundaries
