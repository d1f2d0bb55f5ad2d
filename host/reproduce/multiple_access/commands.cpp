// `vlp reproduce multiple-access-*` (old names: seed000-*): the multiple-access paper's Tables 2, 4, A1-A7
// and the MAI/PIC study. Each writes the CSV in the paper's layout, a markdown
// summary comparing the mean cells (ours/paper) and, via matplotlib, the plots.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "experiments.h"
#include "tables.h"
#include "vlp/common/data_dir.h"
#include "vlp/common/cli_options.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/command_registry.h"

namespace vlp::reproduce::multiple_access {
namespace {

struct Options {
  int trials = 100;
  std::string out = "seed000-out";
  int threads = 0;
  unsigned long long seed = 0;
  std::string reference_dir = vlp::DataPath("reference");
  bool plots = true;
  double snr_band_hz = 500.0;  // Table 4: band the printed SNR refers to
  std::vector<std::string> inputs;  // what the run reads (Register's callback): no output may be one
};

void AddCommon(CLI::App* sub, const std::shared_ptr<Options>& o, int default_trials) {
  o->trials = default_trials;
  sub->add_option("--trials", o->trials, "Monte-Carlo trials per cell")->check(vlp::cli::Count(1))->capture_default_str();
  vlp::cli::AddRenamedOption(sub, "--out-dir", "--out", o->out, "Output directory", true);
  sub->add_option("--threads", o->threads, "Worker threads (0: all cores)")->check(vlp::cli::Count())->capture_default_str();
  sub->add_option("--seed", o->seed, "Random seed")->check(vlp::cli::Count())->capture_default_str();
  sub->add_option("--reference-dir", o->reference_dir, "Folder with the paper's seed000_*.csv")->capture_default_str();
  sub->add_flag("!--no-plots", o->plots, "Skip the matplotlib plots");
  sub->add_option("--table4-snr-band-hz", o->snr_band_hz,
                  "Table 4: bandwidth the printed SNR refers to (0: fs/2)")
      ->check(vlp::cli::NonNegative())
      ->capture_default_str();
}

struct NoiseTable {
  const char* table;  // table2: `vlp reproduce multiple-access-table2`
  const char* csv;      // seed000_table2_fdma_iq_10bit.csv
  const char* title;
  Technique technique;
  int bits;
};

const char* const kTable4Csv = "seed000_table4_fdma_iq_sim_3emitters.csv";

const NoiseTable kNoiseTables[] = {
    {"table2", "seed000_table2_fdma_iq_10bit.csv", "Table 2: FDMA-IQ, 10 bits", Technique::kIq, 10},
    {"tableA1", "seed000_tableA1_fdma_iq_8bit.csv", "Table A1: FDMA-IQ, 8 bits", Technique::kIq, 8},
    {"tableA2", "seed000_tableA2_cdma_bpsk_8bit.csv", "Table A2: CDMA-BPSK, 8 bits", Technique::kCdma, 8},
    {"tableA3", "seed000_tableA3_cdma_bpsk_10bit.csv", "Table A3: CDMA-BPSK, 10 bits", Technique::kCdma, 10},
    {"tableA4", "seed000_tableA4_fdma_bpf_8bit.csv", "Table A4: FDMA-BPF, 8 bits", Technique::kBpf, 8},
    {"tableA5", "seed000_tableA5_fdma_bpf_10bit.csv", "Table A5: FDMA-BPF, 10 bits", Technique::kBpf, 10},
    {"tableA6", "seed000_tableA6_fdma_fft_8bit.csv", "Table A6: FDMA-FFT, 8 bits", Technique::kFft, 8},
    {"tableA7", "seed000_tableA7_fdma_fft_10bit.csv", "Table A7: FDMA-FFT, 10 bits", Technique::kFft, 10},
};

std::vector<std::string> SnrColumns(const std::vector<double>& snr, const char* unit) {
  std::vector<std::string> out;
  for (double s : snr) out.push_back("snr_" + std::to_string(static_cast<int>(std::lround(s))) + unit);
  return out;
}

Table DropFirstColumn(Table t) {
  t.header.erase(t.header.begin() + 2);
  for (auto& v : t.values) v.erase(v.begin());
  return t;
}

void WriteText(const std::filesystem::path& p, const std::string& text, const Options& o) {
  vlp::WriteTextFile(p.string(), text, o.inputs);
}

std::string PlotScript() { return vlp::DataPath("scripts/plot_multiple_access.py"); }

void Plot(const Options& o) {
  const std::string cmd = "/usr/bin/python3 '" + PlotScript() + "' '" + o.out + "'";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "vlp: warning: plotting failed (%s)\n", cmd.c_str());
}

// Runs one of Tables 2/A1-A7; returns its markdown section.
std::string RunNoiseTable(const NoiseTable& nt, const Options& o, double* seconds) {
  const std::filesystem::path dir = o.out;
  NoiseExperimentConfig cfg;
  cfg.technique = nt.technique;
  cfg.bits = nt.bits;
  for (int s = 57; s <= 107; s += 5) cfg.snr_dbhz.push_back(s);
  cfg.trials = o.trials;
  cfg.threads = o.threads;
  cfg.seed = o.seed;
  cfg.keep_points = nt.technique == Technique::kIq ? 40 : 0;
  const auto res = RunNoiseExperiment(cfg);
  if (seconds) *seconds = res.seconds;
  std::vector<std::string> keys;
  for (int p = 1; p <= 10; ++p) keys.push_back(std::to_string(p));
  const Table ours = MakeTable("position_index", SnrColumns(cfg.snr_dbhz, "dBHz"), keys, res.cells);
  WriteTable((dir / nt.csv).string(), ours, o.inputs);
  if (!res.points.empty()) {
    vlp::OutputFile out((dir / ("seed000_fig14_points_" + std::to_string(nt.bits) + "bit.csv")).string(), o.inputs);
    std::ostream& f = out.stream();
    f << "position_index,snr_dbhz,true_x_mm,true_y_mm,x_mm,y_mm\n";
    for (const auto& p : res.points) f << p.position << ',' << p.snr << ',' << p.true_x << ',' << p.true_y << ',' << p.x << ',' << p.y << '\n';
    out.Commit();
  }
  const Table paper = ReadTable(o.reference_dir + "/" + nt.csv);
  const Comparison all = CompareMeans(ours, paper, 0.25);
  const Comparison no57 = CompareMeans(DropFirstColumn(ours), DropFirstColumn(paper), 0.25);
  std::ostringstream md;
  char line[512];
  std::snprintf(line, sizeof line,
                "## %s\n\n%d trials per cell, %.1f s. Mean cells within +/-25%%: %d/%d (all columns), "
                "%d/%d (62-107 dBHz). Ratio ours/paper: median %.3f, range %.3f-%.3f (62-107 dBHz: %.3f-%.3f).\n\n",
                nt.title, o.trials, res.seconds, all.within, all.cells, no57.within, no57.cells, all.median_ratio,
                all.min_ratio, all.max_ratio, no57.min_ratio, no57.max_ratio);
  md << line << all.markdown << "\n";
  // Outputs keep the paper's data-set name (seed000, as in data/reference).
  const std::string label = std::string("seed000-") + nt.table;
  std::printf("%s: %d/%d mean cells within 25%% (%d/%d without 57 dBHz), median ratio %.3f, %.1f s\n", label.c_str(),
              all.within, all.cells, no57.within, no57.cells, all.median_ratio, res.seconds);
  WriteText(dir / (label + "_summary.md"), md.str(), o);
  return md.str();
}

const std::vector<int> kWindows{10, 100, 200, 500, 750, 1000, 2000, 5000, 7500, 10000, 20000, 50000};

std::string RunTable4(const Options& o, double band_hz) {
  const std::filesystem::path dir = o.out;
  WindowExperimentConfig cfg;
  cfg.windows = kWindows;
  for (int s = 23; s <= 73; s += 5) cfg.snr_db.push_back(s);
  cfg.snr_band_hz = band_hz;
  cfg.trials = o.trials;
  cfg.threads = o.threads;
  cfg.seed = o.seed;
  const auto res = RunWindowExperiment(cfg);
  std::vector<std::string> keys;
  for (int w : kWindows) keys.push_back(std::to_string(w));
  const Table ours = MakeTable("window_samples", SnrColumns(cfg.snr_db, "dB"), keys, res.cells);
  WriteTable((dir / kTable4Csv).string(), ours, o.inputs);
  const Table paper = ReadTable(o.reference_dir + "/" + kTable4Csv);
  const Comparison c = CompareMeans(ours, paper, 0.30, {"10", "100", "200", "500", "750"});
  std::ostringstream md;
  char line[512];
  std::snprintf(line, sizeof line,
                "## Table 4: FDMA-IQ, three emitters, SNR in dB referred to a %.0f Hz band\n\n"
                "%d trials per cell, %.1f s. Mean cells (windows >= 1000) within +/-30%%: %d/%d; ratio median %.3f, "
                "range %.3f-%.3f.\n\n",
                band_hz, o.trials, res.seconds, c.within, c.cells, c.median_ratio, c.min_ratio, c.max_ratio);
  md << line << c.markdown << "\n";
  std::printf("seed000-table4 (band %.0f Hz): %d/%d mean cells (windows >= 1000) within 30%%, median ratio %.3f, %.1f s\n",
              band_hz, c.within, c.cells, c.median_ratio, res.seconds);
  WriteText(dir / "seed000-table4_summary.md", md.str(), o);
  return md.str();
}

std::string RunMai(const Options& o, int iterations) {
  const std::filesystem::path dir = o.out;
  const auto res = RunMaiExperiment(o.trials, iterations, o.seed, o.threads);
  {
    vlp::OutputFile pic((dir / "seed000_mai_pic.csv").string(), o.inputs);
    std::ostream& f = pic.stream();
    f << "emitters,bias_no_pic_um_mean,bias_no_pic_um_max,bias_pic_um_mean,bias_pic_um_max\n";
    for (const auto& r : res.rows)
      f << r.emitters << ',' << r.bias_no_pic_um_mean << ',' << r.bias_no_pic_um_max << ',' << r.bias_pic_um_mean << ','
        << r.bias_pic_um_max << '\n';
    pic.Commit();
    vlp::OutputFile points((dir / "seed000_mai_points.csv").string(), o.inputs);
    std::ostream& p = points.stream();
    p << "scenario,emitter,true_x_mm,true_y_mm,x_no_pic_mm,y_no_pic_mm,x_pic_mm,y_pic_mm\n";
    for (const auto& q : res.points)
      p << q.scenario << ',' << q.emitter << ',' << q.true_x << ',' << q.true_y << ',' << q.x_no_pic << ','
        << q.y_no_pic << ',' << q.x_pic << ',' << q.y_pic << '\n';
    points.Commit();
  }
  std::ostringstream md;
  md << "## MAI: CDMA-BPSK (10-bit Kasami, zero code offset, no noise), impact-point bias without / with PIC ("
     << iterations << " iteration" << (iterations == 1 ? "" : "s") << "), " << o.trials << " random layouts each\n\n";
  md << "| emitters | no PIC mean (um) | no PIC max (um) | PIC mean (um) | PIC max (um) | reduction |\n|---|---|---|---|---|---|\n";
  for (const auto& r : res.rows) {
    char line[256];
    std::snprintf(line, sizeof line, "| %d | %.3g | %.3g | %.3g | %.3g | %.1fx |\n", r.emitters, r.bias_no_pic_um_mean,
                  r.bias_no_pic_um_max, r.bias_pic_um_mean, r.bias_pic_um_max, r.bias_no_pic_um_mean / r.bias_pic_um_mean);
    md << line;
  }
  md << "\nFig. 16 layout (5 emitters, 90 cm cross):\n\n| bits | no PIC mean (um) | PIC mean (um) |\n|---|---|---|\n";
  for (const auto& r : res.fig16) {
    char line[128];
    std::snprintf(line, sizeof line, "| %d | %.3g | %.3g |\n", r.emitters, r.bias_no_pic_um_mean, r.bias_pic_um_mean);
    md << line;
  }
  char line[256];
  std::snprintf(line, sizeof line, "\nFDMA (IQ, 1 kHz low-pass, 10000 samples), three emitters, no noise: bias %.3g um (target < 0.01 um).\n\n",
                res.fdma_three_emitter_bias_um);
  md << line;
  std::printf("seed000-mai: FDMA 3-emitter bias %.3g um; CDMA 2..10 emitters mean bias no-PIC/PIC (um):", res.fdma_three_emitter_bias_um);
  for (const auto& r : res.rows) std::printf(" %d:%.3g/%.3g", r.emitters, r.bias_no_pic_um_mean, r.bias_pic_um_mean);
  std::printf("\n");
  WriteText(dir / "seed000-mai_summary.md", md.str(), o);
  return md.str();
}

// The 8-bit / 10-bit ratio of the mean error (paper: about 2, i.e. 10-bit halves it).
std::string LengthRatio(const Options& o) {
  const auto dir = std::filesystem::path(o.out);
  std::ostringstream md;
  md << "## 10-bit / 8-bit mean-error ratio (paper: ~0.5)\n\n| technique | ours | paper |\n|---|---|---|\n";
  const char* pairs[4][3] = {{"IQ", "seed000_table2_fdma_iq_10bit.csv", "seed000_tableA1_fdma_iq_8bit.csv"},
                             {"CDMA", "seed000_tableA3_cdma_bpsk_10bit.csv", "seed000_tableA2_cdma_bpsk_8bit.csv"},
                             {"BPF", "seed000_tableA5_fdma_bpf_10bit.csv", "seed000_tableA4_fdma_bpf_8bit.csv"},
                             {"FFT", "seed000_tableA7_fdma_fft_10bit.csv", "seed000_tableA6_fdma_fft_8bit.csv"}};
  for (auto& p : pairs) {
    auto ratio = [](const Table& a, const Table& b) {
      double s = 0;
      int n = 0;
      for (size_t r = 0; r < a.keys.size(); ++r)
        if (a.statistic[r] == "mean")
          for (size_t i = 0; i < a.values[r].size(); ++i) {
            s += std::log(a.values[r][i] / b.values[r][i]);
            ++n;
          }
      return std::exp(s / n);
    };
    const double ours = ratio(ReadTable((dir / p[1]).string()), ReadTable((dir / p[2]).string()));
    const double paper = ratio(ReadTable(o.reference_dir + "/" + p[1]), ReadTable(o.reference_dir + "/" + p[2]));
    char line[128];
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f |\n", p[0], ours, paper);
    md << line;
  }
  return md.str() + "\n";
}

const char* kConventions =
    "# seed000 reproduction: multiple-access discrimination (PSD VLP)\n\n"
    "Conventions found to reproduce the paper (see docs/scenario.md):\n"
    "- Tables 2, A1-A7: Appendix A with Ps = power of the *sum* of the four anode signals (the paper's wording), "
    "SNR in dBHz over BW = fs/2, sigma per channel = sqrt(Pn/4). Emitter at (0,0,3) m, 10 receiver positions on a "
    "triangular grid over one octant of the PSD (f = 8 mm, 9x9 mm PSD), random carrier phase / code delay per trial.\n"
    "- The paper's 57 dBHz column does not follow the 1/sqrt(SNR) trend of the other ten columns: it is ~3.2x the "
    "62 dBHz value (10^(5/20) = 1.78 expected), i.e. what a 52 dBHz simulation gives. Our 57 dBHz cells are therefore "
    "~0.55x the paper's; they are listed but the 62-107 dBHz counts are given separately.\n"
    "- Table 4: IQ with a 1 kHz-wide band (two 500 Hz Butterworth low-pass sections), per-sample magnitude averaged "
    "over the window; error = mean over the three emitters. Referring the printed SNR to the full 1 kHz band gives "
    "every cell 0.60-0.70x the paper (right shape, constant factor); referring it to the 500 Hz one-sided width of "
    "the IQ low-pass (N0 = Ps / (10^(SNR/10) 500 Hz), the default, --table4-snr-band-hz) brings the cells to ~0.9x.\n\n";

std::string RunAll(const Options& o) {
  std::string md = kConventions;
  double table2_seconds = 0.0;
  for (const auto& nt : kNoiseTables) {
    double s = 0.0;
    md += RunNoiseTable(nt, o, &s);
    if (std::string(nt.table) == "table2") table2_seconds = s;
  }
  md += LengthRatio(o);
  md += RunTable4(o, o.snr_band_hz);
  md += RunMai(o, 1);
  char line[256];
  std::snprintf(line, sizeof line, "Full Table 2 (%d trials x 110 cells) took %.1f s on this machine.\n", o.trials,
                table2_seconds);
  md += line;
  WriteText(std::filesystem::path(o.out) / "summary.md", md, o);
  return md;
}

// `vlp reproduce multiple-access-<table>`, and its old name seed000-<table>:
// `run` compares with `reference_csvs` (in --reference-dir) and, with `plots`,
// is followed by the plots (unless --no-plots).
void Register(const std::string& table, const std::string& help, int default_trials,
              const std::vector<std::string>& reference_csvs, bool plots, std::function<void(const Options&)> run) {
  static std::vector<std::unique_ptr<vlp::CommandRegistrar>> keep;
  const std::string name = "multiple-access-" + table;
  keep.push_back(std::make_unique<vlp::CommandRegistrar>("reproduce", name, [=](CLI::App& reproduce) {
    for (CLI::App* sub : {reproduce.add_subcommand(name, help),
                          vlp::cli::AddOldSubcommandName(reproduce, "seed000-" + table, name)}) {
      auto o = std::make_shared<Options>();
      AddCommon(sub, o, default_trials);
      sub->callback([o, run, reference_csvs, plots] {
        Options run_options = *o;
        run_options.plots = plots && o->plots;
        for (const std::string& csv : reference_csvs) run_options.inputs.push_back(o->reference_dir + "/" + csv);
        if (run_options.plots) run_options.inputs.push_back(PlotScript());
        vlp::CreateOutputDir(o->out, run_options.inputs);  // before any work
        run(run_options);
        if (run_options.plots) Plot(run_options);
        vlp::FlushStdout();
      });
    }
  }));
}

const bool kRegistered = [] {
  std::vector<std::string> every_csv{kTable4Csv};
  for (const auto& nt : kNoiseTables) {
    const NoiseTable* t = &nt;
    every_csv.push_back(nt.csv);
    Register(nt.table, std::string(nt.title) + " of the multiple-access paper", 100, {nt.csv}, true,
             [t](const Options& o) { RunNoiseTable(*t, o, nullptr); });
  }
  Register("table4", "Table 4 of the multiple-access paper (3 emitters, IQ, window length x SNR)", 50, {kTable4Csv},
           false, [](const Options& o) { RunTable4(o, o.snr_band_hz); });
  Register("mai", "CDMA MAI bias with/without PIC for 2..10 emitters; FDMA 3-emitter bias", 20, {}, true,
           [](const Options& o) { RunMai(o, 1); });
  Register("all", "All the multiple-access paper's tables, summary.md and the plots (Figs. 13, 14, 16, 17)", 100,
           every_csv, true, [](const Options& o) { RunAll(o); });
  return true;
}();

}  // namespace
}  // namespace vlp::reproduce::multiple_access
