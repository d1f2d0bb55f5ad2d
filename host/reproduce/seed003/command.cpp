// `vlp reproduce seed003 --runs N --out DIR`
#include <memory>

#include "reproduction.h"
#include "vlp/common/reproduction_registry.h"

namespace {

const vlp::ReproductionRegistrar kRegistrar("seed003", [](CLI::App& reproduce) {
  auto o = std::make_shared<vlp::seed003::ReproductionOptions>();
  o->reference_dir = VLP_SEED003_REFERENCE_DIR;
  o->ga_script = VLP_SEED003_GA_SCRIPT;
  o->plot_script = VLP_SEED003_PLOT_SCRIPT;
  auto* sub = reproduce.add_subcommand(
      "seed003",
      "Weak-calibration paper (Tables 2-7, Figure 7) in simulation: Ceres weak calibration vs the paper,\n"
      "a DEAP genetic-algorithm peer and a formal calibration. Writes seed003_table{2..7}_*.csv,\n"
      "seed003_peers.csv, seed003_fig7_cdf.png and summary.md into --out.");
  sub->add_option("--runs", o->runs, "runs per case (paper: 100)")->capture_default_str();
  sub->add_option("--out", o->out_dir, "output folder")->required();
  sub->add_option("--seed", o->seed, "random seed")->capture_default_str();
  sub->add_option("--starts", o->starts, "multi-start count per weak calibration")->capture_default_str();
  sub->add_option("--impact-sigma-um", o->impact_sigma_um, "impact-point error, 1 sigma per axis")->capture_default_str();
  sub->add_option("--psd-pincushion", o->psd_pincushion_per_mm2, "PSD pin-cushion non-linearity p (1/mm^2)")
      ->capture_default_str();
  sub->add_option("--reference-dir", o->reference_dir, "folder with the paper's seed003_*.csv")->capture_default_str();
  sub->add_option("--ga-script", o->ga_script, "GA peer script (empty: skip the GA peer)")->capture_default_str();
  sub->add_option("--ga-max-generations", o->ga_max_generations, "GA generation limit (0: 100 x nvars)");
  sub->add_option("--plot-script", o->plot_script, "CDF plot script (empty: no plot)")->capture_default_str();
  sub->callback([o] { vlp::seed003::RunReproduction(*o); });
});

}  // namespace
