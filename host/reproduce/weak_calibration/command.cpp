// `vlp reproduce weak-calibration --runs N --out-dir DIR` (old name: seed003)
#include <memory>

#include "reproduction.h"
#include "vlp/common/data_dir.h"
#include "vlp/common/output_file.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/command_registry.h"

namespace {

// The options and the run, on the new name and on the old one alike.
void Configure(CLI::App* sub) {
  auto o = std::make_shared<vlp::reproduce::weak_calibration::ReproductionOptions>();
  o->reference_dir = vlp::DataPath("reference");
  o->ga_script = vlp::DataPath("scripts/ga_calibrate.py");
  o->plot_script = vlp::DataPath("scripts/plot_cdf.py");
  using namespace vlp::cli;
  sub->add_option("--runs", o->runs, "runs per case (paper: 100)")->check(Count(1))->capture_default_str();
  AddRenamedOption(sub, "--out-dir", "--out", o->out_dir, "output folder", true);
  sub->add_option("--seed", o->seed, "random seed")->check(Count())->capture_default_str();
  sub->add_option("--starts", o->starts, "multi-start count per weak calibration")->check(Count(1))->capture_default_str();
  sub->add_option("--impact-sigma-um", o->impact_sigma_um, "impact-point error, 1 sigma per axis")
      ->check(NonNegative())
      ->capture_default_str();
  AddRenamedOption(sub, "--psd-pincushion-per-mm2", "--psd-pincushion", o->psd_pincushion_per_mm2,
                   "PSD pin-cushion non-linearity p (1/mm^2)", Finite());
  sub->add_option("--reference-dir", o->reference_dir, "folder with the paper's seed003_*.csv")->capture_default_str();
  sub->add_option("--ga-script", o->ga_script, "GA peer script (empty: skip the GA peer)")->capture_default_str();
  sub->add_option("--ga-max-generations", o->ga_max_generations, "GA generation limit (0: 100 x nvars)")
      ->check(Count());
  sub->add_option("--plot-script", o->plot_script, "CDF plot script (empty: no plot)")->capture_default_str();
  sub->callback([o] {
    vlp::reproduce::weak_calibration::RunReproduction(*o);
    vlp::FlushStdout();
  });
}

const vlp::CommandRegistrar kRegistrar("reproduce", "weak-calibration", [](CLI::App& reproduce) {
  Configure(reproduce.add_subcommand(
      "weak-calibration",
      "Weak-calibration paper (Tables 2-7, Figure 7) in simulation: Ceres weak calibration vs the paper,\n"
      "a DEAP genetic-algorithm peer and a formal calibration. Writes seed003_table{2..7}_*.csv,\n"
      "seed003_peers.csv, seed003_fig7_cdf.png and summary.md into --out-dir."));
  Configure(vlp::cli::AddOldSubcommandName(reproduce, "seed003", "weak-calibration"));
});

}  // namespace
