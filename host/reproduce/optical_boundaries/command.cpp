// `vlp reproduce optical-boundaries --out-dir DIR [--points N] [--radius-step-mm S]`
// (old name: seed002)
#include <memory>

#include "reproduction.h"
#include "vlp/common/data_dir.h"
#include "vlp/common/output_file.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"

namespace {

// The options and the run, on the new name and on the old one alike.
void Configure(CLI::App* sub) {
  auto o = std::make_shared<vlp::reproduce::optical_boundaries::ReproductionOptions>();
  o->reference_dir = vlp::DataPath("reference");
  vlp::cli::AddRenamedOption(sub, "--out-dir", "--out", o->out_dir, "output folder", true);
  sub->add_option("--points", o->points, "random points per beam radius (paper: 100000)")
      ->check(vlp::cli::Count(1))
      ->capture_default_str();
  sub->add_option("--radius-step-mm", o->radius_step_mm, "beam radius step (paper: 1 mm)")
      ->check(vlp::cli::Positive())
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "random seed")->check(vlp::cli::Count())->capture_default_str();
  sub->add_option("--reference-dir", o->reference_dir, "folder with seed002_headline_numbers.csv")
      ->capture_default_str();
  sub->callback([o] {
    vlp::reproduce::optical_boundaries::RunReproduction(*o);
    vlp::FlushStdout();
  });
}

const vlp::CommandRegistrar kRegistrar("reproduce", "optical-boundaries", [](CLI::App& reproduce) {
  Configure(reproduce.add_subcommand(
      "optical-boundaries",
      "Optical-boundaries paper: Table 4's receiver noise and SNR (Section 5.1) and Algorithm 1's proximity\n"
      "positioning error for 1 ... 2048 LEDs (Section 5.2), compared with the paper; threshold angles by\n"
      "eqs. 9-13 for the record. Writes seed002_section52_mlem.csv, seed002_headline.csv and summary.md."));
  Configure(vlp::cli::AddOldSubcommandName(reproduce, "seed002", "optical-boundaries"));
});

}  // namespace
