// `vlp reproduce seed002 --out DIR [--points N] [--radius-step-mm S]`
#include <memory>

#include "reproduction.h"
#include "vlp/common/reproduction_registry.h"

namespace {

const vlp::ReproductionRegistrar kRegistrar("seed002", [](CLI::App& reproduce) {
  auto o = std::make_shared<vlp::seed002::ReproductionOptions>();
  o->reference_dir = VLP_SEED002_REFERENCE_DIR;
  auto* sub = reproduce.add_subcommand(
      "seed002",
      "Optical-boundaries paper: Table 4's receiver noise and SNR (Section 5.1) and Algorithm 1's proximity\n"
      "positioning error for 1 ... 2048 LEDs (Section 5.2), compared with the paper; threshold angles by\n"
      "eqs. 9-13 for the record. Writes seed002_section52_mlem.csv, seed002_headline.csv and summary.md.");
  sub->add_option("--out", o->out_dir, "output folder")->required();
  sub->add_option("--points", o->points, "random points per beam radius (paper: 100000)")->capture_default_str();
  sub->add_option("--radius-step-mm", o->radius_step_mm, "beam radius step (paper: 1 mm)")->capture_default_str();
  sub->add_option("--seed", o->seed, "random seed")->capture_default_str();
  sub->add_option("--reference-dir", o->reference_dir, "folder with seed002_headline_numbers.csv")
      ->capture_default_str();
  sub->callback([o] { vlp::seed002::RunReproduction(*o); });
});

}  // namespace
