#include "reproduction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "experiment.h"
#include "ga_peer.h"
#include "vlp/common/csv_table.h"
#include "vlp/calib/weak_calibration.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/progress.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::reproduce::weak_calibration {
namespace {

using locate::HeightMode;

struct Pair {
  const char* name;
  std::array<int, 2> emitters;
};
const Pair kPairs[2] = {{"2-4", {1, 3}}, {"3-4", {2, 3}}};
const HeightMode kHeights[2] = {HeightMode::kComputed, HeightMode::kKnown};
const char* HeightName(HeightMode h) { return h == HeightMode::kComputed ? "calculated" : "known"; }

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}
double Std(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0;
}

std::mt19937 RunRng(unsigned seed, int run, int table, int which) {
  std::seed_seq seq{seed, static_cast<unsigned>(run), static_cast<unsigned>(table), static_cast<unsigned>(which)};
  return std::mt19937(seq);
}

// The paper's tables in --reference-dir; ours have the same names and layouts.
struct ReferenceTable {
  const char* name;
  int key_columns;  // the non-numeric leading columns
};
const ReferenceTable kTable2{"seed003_table2_weak_calibration.csv", 2}, kTable3{"seed003_table3_formal_calibration.csv", 2},
    kTable4{"seed003_table4_rotation.csv", 1}, kTable5{"seed003_table5_mean_error_100runs.csv", 3},
    kTable6{"seed003_table6_std_error_100runs.csv", 3}, kTable7{"seed003_table7_nine_points.csv", 2};

// What the run reads: no output may be one of them.
std::vector<std::string> Inputs(const ReproductionOptions& o) {
  std::vector<std::string> inputs;
  for (const ReferenceTable& t : {kTable2, kTable3, kTable4, kTable5, kTable6, kTable7})
    inputs.push_back(o.reference_dir + "/" + t.name);
  for (const std::string* script : {&o.ga_script, &o.plot_script})
    if (!script->empty()) inputs.push_back(*script);
  return inputs;
}

std::unique_ptr<OutputFile> OpenOut(const std::string& path, const std::vector<std::string>& inputs) {
  return std::make_unique<OutputFile>(path, inputs);
}

// Paper values keyed by the non-numeric leading columns, e.g. "2-4,calculated,1".
std::map<std::string, std::vector<double>> ReadReference(const std::string& dir, const ReferenceTable& table) {
  const std::string path = dir + "/" + table.name;
  std::map<std::string, std::vector<double>> values;
  std::ifstream probe(path);
  if (!probe) return values;
  const CsvTable t = CsvTable::Read(path);
  for (size_t r = 0; r < t.num_rows(); ++r) {
    std::string key;
    for (int k = 0; k < table.key_columns; ++k) key += (k ? "," : "") + t.Text(r, k);
    std::vector<double> v;
    for (size_t c = table.key_columns; c < t.num_columns(); ++c) v.push_back(t.Number(r, c));
    values[key] = v;
  }
  return values;
}

struct Row {  // one line of the summary's comparison tables
  std::string table, key, quantity;
  double ours, paper;
  bool weak_mean;  // counts for "every weak mean error <= paper"
};

// Files for trying the commands by hand: `vlp calibrate example/obs.csv --site
// example/site.toml --out calib.toml`, then `vlp locate example/impacts.csv --calib calib.toml`
// (compare with example/truth.csv).
void WriteExample(const Scenario& scenario, const WeakInputs& in, const std::string& dir,
                  const std::vector<std::string>& inputs) {
  CreateOutputDir(dir, inputs);
  auto obs = OpenOut(dir + "/obs.csv", inputs);
  calib::WriteObservations(obs->stream(), in.positions);
  obs->Commit();
  auto f = OpenOut(dir + "/site.toml", inputs);
  const calib::Site& s = in.site;
  f->Printf("# seed003 example site (emitters measured within +-%g mm)\n[psd]\nlength_x_mm = %g\nlength_y_mm = %g\n\n",
               s.emitters[0].tolerance_mm, s.psd_size_x_mm, s.psd_size_y_mm);
  f->Printf("[lens]\nf_nominal_mm = %g\nf_min_mm = %g\nf_max_mm = %g\ncenter_bound_mm = %g\nk1_bound_per_mm2 = %g\n\n",
               s.f_nominal_mm, s.f_min_mm, s.f_max_mm, s.center_bound_mm, s.k1_bound_per_mm2);
  f->Printf("[misalignment]\nbound_deg = %g\n\n[calibration]\nimpact_sigma_mm = %g\nstarts = %d\n",
               s.misalignment_bound_deg, s.impact_sigma_mm, s.starts);
  for (const auto& e : s.emitters)
    f->Printf("\n[[emitter]]\nid = \"%s\"\nx_mm = %.3f\ny_mm = %.3f\nz_mm = %.3f\ntolerance_mm = %g\n", e.id.c_str(),
                 e.xyz_mm[0], e.xyz_mm[1], e.xyz_mm[2], e.tolerance_mm);
  f->Commit();
  auto impacts = OpenOut(dir + "/impacts.csv", inputs);
  auto truth = OpenOut(dir + "/truth.csv", inputs);
  impacts->Printf("window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags\n");
  truth->Printf("window,t_s,x_mm,y_mm,z_mm,yaw_deg\n");
  const double frequency[4] = {50e3, 60e3, 70e3, 80e3};
  for (size_t w = 0; w < scenario.floor().size(); ++w) {
    const Measurement& m = scenario.floor()[w];
    for (int j = 0; j < 4; ++j)
      impacts->Printf("%zu,%.1f,%s,%.0f,%.6f,%.6f,1.0,60.0,%d\n", w, 0.1 * w, EmitterId(j).c_str(), frequency[j],
                   m.x_mm[j], m.y_mm[j], m.on_psd[j] ? 0 : 1);
    truth->Printf("%zu,%.1f,%.3f,%.3f,%.3f,%.4f\n", w, 0.1 * w, m.truth.x_mm, m.truth.y_mm, m.truth.z_mm,
                 m.truth.yaw_rad * geometry::kDegreesPerRadian);
  }
  impacts->Commit();
  truth->Commit();
}

}  // namespace

void RunReproduction(const ReproductionOptions& o) {
  if (o.runs < 1) throw Error("--runs", "must be >= 1");
  const std::vector<std::string> inputs = Inputs(o);
  CreateOutputDir(o.out_dir, inputs);
  const std::string dir = o.out_dir + "/";
  const auto t_start = std::chrono::steady_clock::now();
  Scenario scenario(ScenarioOptions{o.impact_sigma_um, o.psd_pincushion_per_mm2, o.seed});

  // Tables 5/6 (and 2 = run 0 of case 1): per pair, height, case: per-run mean and std.
  std::map<std::string, std::vector<double>> run_mean, run_std;
  std::map<std::string, ErrorStats> table2;
  WeakInputs peer_inputs;
  calib::Calibration peer_calibration;
  int failures = 0;
  // The runs of Tables 5/6, then Table 7's and the rotation test's.
  Progress progress("reproduce weak-calibration", 3 * static_cast<size_t>(o.runs), "runs");
  for (int run = 0; run < o.runs; ++run) {
    progress.Update(static_cast<size_t>(run));
    for (const auto& c : Cases()) {
      for (int p = 0; p < 2; ++p) {
        std::mt19937 rng = RunRng(o.seed, run, c.number, p);
        WeakInputs in = MakeWeakInputs(scenario, kPairs[p].emitters, Scenario::SixCalibrationPoints(), c, rng);
        in.site.starts = o.starts;
        const calib::Calibration cal = calib::CalibrateWeak(in.site, in.positions, "seed003").calibration;
        if (run == 0 && c.number == 1 && p == 0) peer_inputs = in, peer_calibration = cal;
        for (HeightMode h : kHeights) {
          const ErrorStats s = EvaluatePositioning(scenario, cal, kPairs[p].emitters, h);
          failures += s.failures;
          const std::string key = std::string(kPairs[p].name) + "," + HeightName(h) + "," + std::to_string(c.number);
          run_mean[key].push_back(s.mean);
          run_std[key].push_back(s.std);
          if (run == 0 && c.number == 1) table2[std::string(kPairs[p].name) + "," + HeightName(h)] = s;
        }
      }
    }
  }
  // Table 7: nine calibration points, case 1, pair 2-4.
  std::map<std::string, std::vector<double>> nine_mean, nine_std;
  for (int run = 0; run < o.runs; ++run) {
    progress.Update(static_cast<size_t>(o.runs + run));
    std::mt19937 rng = RunRng(o.seed, run, 7, 0);
    WeakInputs in = MakeWeakInputs(scenario, kPairs[0].emitters, Scenario::NineCalibrationPoints(), Cases()[0], rng);
    in.site.starts = o.starts;
    const calib::Calibration cal = calib::CalibrateWeak(in.site, in.positions, "seed003").calibration;
    for (HeightMode h : kHeights) {
      const ErrorStats s = EvaluatePositioning(scenario, cal, kPairs[0].emitters, h);
      nine_mean[HeightName(h)].push_back(s.mean);
      nine_std[HeightName(h)].push_back(s.std);
    }
  }
  // Formal reference (Table 3) and the rotation test (Table 4).
  std::mt19937 formal_rng = RunRng(o.seed, 0, 3, 0);
  const WeakInputs formal_in = MakeFormalInputs(scenario, formal_rng);
  const auto t_formal = std::chrono::steady_clock::now();
  calib::Calibration formal = calib::CalibrateWeak(formal_in.site, formal_in.positions, "formal").calibration;
  formal.plane_z_mm = scenario.floor()[0].truth.z_mm;  // a formal set-up knows its floor plane
  const double formal_wall_s = Seconds(t_formal);
  std::map<std::string, ErrorStats> table3;
  for (int p = 0; p < 2; ++p)
    for (HeightMode h : kHeights)
      table3[std::string(kPairs[p].name) + "," + HeightName(h)] = EvaluatePositioning(scenario, formal, kPairs[p].emitters, h);
  std::mt19937 rot_rng = RunRng(o.seed, 0, 4, 0);
  WeakInputs rot_in = MakeWeakInputs(scenario, {0, 3}, Scenario::SixCalibrationPoints(), Cases()[0], rot_rng);
  rot_in.site.starts = o.starts;
  const ErrorStats rot_weak = EvaluateRotation(scenario, calib::CalibrateWeak(rot_in.site, rot_in.positions).calibration);
  const ErrorStats rot_formal = EvaluateRotation(scenario, formal);
  std::vector<double> rot_weak_runs = {rot_weak.mean};
  for (int run = 1; run < o.runs; ++run) {
    progress.Update(static_cast<size_t>(2 * o.runs + run));
    std::mt19937 rng = RunRng(o.seed, run, 4, 0);
    WeakInputs in = MakeWeakInputs(scenario, {0, 3}, Scenario::SixCalibrationPoints(), Cases()[0], rng);
    in.site.starts = o.starts;
    rot_weak_runs.push_back(EvaluateRotation(scenario, calib::CalibrateWeak(in.site, in.positions).calibration).mean);
  }

  progress.Update(3 * static_cast<size_t>(o.runs));
  progress.Finish();

  // Peers on the same data (run 0, case 1, pair 2-4), height calculated.
  const int kTimingRepeats = std::max(1, o.timing_repeats);
  const auto t_ceres = std::chrono::steady_clock::now();
  for (int k = 0; k < kTimingRepeats; ++k) calib::CalibrateWeak(peer_inputs.site, peer_inputs.positions);
  const double ceres_wall_s = Seconds(t_ceres) / kTimingRepeats;
  const double ceres_error = EvaluatePositioning(scenario, peer_calibration, kPairs[0].emitters, HeightMode::kComputed).mean;
  const double formal_error = EvaluatePositioning(scenario, formal, kPairs[0].emitters, HeightMode::kComputed).mean;
  bool have_ga = false;
  GaPeerResult ga;
  double ga_error = 0;
  if (!o.ga_script.empty()) {
    ga = RunGaPeer(peer_inputs, o.ga_script, o.out_dir, inputs, o.seed, o.ga_max_generations);
    ga_error = EvaluatePositioning(scenario, ga.calibration, kPairs[0].emitters, HeightMode::kComputed).mean;
    have_ga = true;
  }

  // CSVs with the reference layouts.
  auto f = OpenOut(dir + kTable2.name, inputs);
  f->Printf("emitters,height,mean_mm,std_mm,max_mm\n");
  for (HeightMode h : kHeights)
    for (const auto& pr : kPairs) {
      const ErrorStats& s = table2[std::string(pr.name) + "," + HeightName(h)];
      f->Printf("%s,%s,%.2f,%.2f,%.2f\n", pr.name, HeightName(h), s.mean, s.std, s.max);
    }
  f->Commit();
  f = OpenOut(dir + kTable3.name, inputs);
  f->Printf("emitters,height,mean_mm,std_mm,max_mm\n");
  for (HeightMode h : kHeights)
    for (const auto& pr : kPairs) {
      const ErrorStats& s = table3[std::string(pr.name) + "," + HeightName(h)];
      f->Printf("%s,%s,%.2f,%.2f,%.2f\n", pr.name, HeightName(h), s.mean, s.std, s.max);
    }
  f->Commit();
  f = OpenOut(dir + kTable4.name, inputs);
  f->Printf("calibration,mean_deg,std_deg,max_deg\nweak,%.3f,%.3f,%.3f\nformal,%.3f,%.3f,%.3f\n", rot_weak.mean,
               rot_weak.std, rot_weak.max, rot_formal.mean, rot_formal.std, rot_formal.max);
  f->Commit();
  auto f5 = OpenOut(dir + kTable5.name, inputs);
  auto f6 = OpenOut(dir + kTable6.name, inputs);
  f5->Printf("emitters,height,case,receiver_sigma_mm,emitter_bound_mm,mean_of_mean_mm,std_of_mean_mm\n");
  f6->Printf("emitters,height,case,receiver_sigma_mm,emitter_bound_mm,mean_of_std_mm,std_of_std_mm\n");
  for (HeightMode h : kHeights)
    for (const auto& pr : kPairs)
      for (const auto& c : Cases()) {
        const std::string key = std::string(pr.name) + "," + HeightName(h) + "," + std::to_string(c.number);
        f5->Printf("%s,%g,%g,%.2f,%.2f\n", key.c_str(), c.receiver_sigma_mm, c.emitter_bound_mm,
                     Mean(run_mean[key]), Std(run_mean[key]));
        f6->Printf("%s,%g,%g,%.2f,%.2f\n", key.c_str(), c.receiver_sigma_mm, c.emitter_bound_mm,
                     Mean(run_std[key]), Std(run_std[key]));
      }
  f5->Commit();
  f6->Commit();
  f = OpenOut(dir + kTable7.name, inputs);
  f->Printf("emitters,height,mean_of_mean_mm,std_of_mean_mm,mean_of_std_mm,std_of_std_mm\n");
  for (HeightMode h : kHeights)
    f->Printf("2-4,%s,%.2f,%.2f,%.2f,%.2f\n", HeightName(h), Mean(nine_mean[HeightName(h)]),
                 Std(nine_mean[HeightName(h)]), Mean(nine_std[HeightName(h)]), Std(nine_std[HeightName(h)]));
  f->Commit();
  f = OpenOut(dir + "seed003_peers.csv", inputs);
  f->Printf("method,mean_error_mm,wall_s\nceres,%.3f,%.6f\n", ceres_error, ceres_wall_s);
  if (have_ga) f->Printf("ga,%.3f,%.6f\n", ga_error, ga.wall_s);
  f->Printf("formal,%.3f,%.6f\n", formal_error, formal_wall_s);
  f->Commit();
  f = OpenOut(dir + "seed003_fig7_errors.csv", inputs);
  f->Printf("series,error_mm\n");
  for (const auto& [name, stats] : std::map<std::string, const ErrorStats*>{
           {"weak calculated height", &table2["2-4,calculated"]}, {"weak known height", &table2["2-4,known"]},
           {"formal calculated height", &table3["2-4,calculated"]}, {"formal known height", &table3["2-4,known"]}})
    for (double e : stats->errors) f->Printf("%s,%.4f\n", name.c_str(), e);
  f->Commit();

  WriteExample(scenario, peer_inputs, dir + "example", inputs);

  // Summary with ours / paper.
  std::vector<Row> rows;
  const auto r2 = ReadReference(o.reference_dir, kTable2);
  const auto r3 = ReadReference(o.reference_dir, kTable3);
  const auto r4 = ReadReference(o.reference_dir, kTable4);
  const auto r5 = ReadReference(o.reference_dir, kTable5);
  const auto r6 = ReadReference(o.reference_dir, kTable6);
  const auto r7 = ReadReference(o.reference_dir, kTable7);
  auto paper = [](const std::map<std::string, std::vector<double>>& m, const std::string& key, size_t i) {
    auto it = m.find(key);
    return it == m.end() || it->second.size() <= i ? NAN : it->second[i];
  };
  for (const auto& [key, s] : table2) {
    rows.push_back({"2 weak", key, "mean_mm", s.mean, paper(r2, key, 0), true});
    rows.push_back({"2 weak", key, "max_mm", s.max, paper(r2, key, 2), false});
  }
  for (const auto& [key, s] : table3) rows.push_back({"3 formal", key, "mean_mm", s.mean, paper(r3, key, 0), false});
  rows.push_back({"4 rotation", "weak", "mean_deg", rot_weak.mean, paper(r4, "weak", 0), true});
  rows.push_back({"4 rotation", "formal", "mean_deg", rot_formal.mean, paper(r4, "formal", 0), false});
  for (const auto& [key, v] : run_mean) rows.push_back({"5 (100 runs)", key, "mean_of_mean_mm", Mean(v), paper(r5, key, 2), true});
  for (const auto& [key, v] : run_std) rows.push_back({"6 (100 runs)", key, "mean_of_std_mm", Mean(v), paper(r6, key, 2), false});
  for (const auto& [h, v] : nine_mean)
    rows.push_back({"7 nine points", "2-4," + h, "mean_of_mean_mm", Mean(v), paper(r7, "2-4," + h, 0), true});

  f = OpenOut(dir + "summary.md", inputs);
  f->Printf("# seed003 reproduction: weak calibration of a PSD VLP system (simulation)\n\n");
  f->Printf(
               "%d runs per case, seed %u. Simulated scenario (host/reproduce/weak_calibration/scenario.cpp): emitters 1..4 at "
               "(-600,600), (0,0), (-600,-600), (600,600) mm, z ~2900 mm; 44 floor positions (11 x 4 grid, 100 x 300 "
               "mm), lens 100 mm above the floor, yaw -90 +- 2 deg; lens f = 8.12 mm (nominal 8), C = (0.08, -0.05) "
               "mm, k1 = 1.2e-3 /mm^2, k2 = 1e-5 /mm^4 (not in the weak model), misalignment (0.5, -0.7, 0.3) deg; "
               "9 x 9 mm PSD. Impact-point error %.1f um (1 sigma per axis, fixed per measurement like the paper's "
               "15-s integrations), chosen so that the formal calibration's known-height error is near the paper's "
               "Table 3. Weak calibration: Ceres, 6 positions (or 9), receiver poses estimated with Gaussian priors "
               "(case sigma, yaw -90 deg with sigma 2/sqrt(3) deg), emitters bounded +-case bound around "
               "measured values drawn uniformly within that bound, %d starts. PSD pin-cushion p = %g /mm^2.\n\n",
               o.runs, o.seed, o.impact_sigma_um, o.starts, o.psd_pincushion_per_mm2);
  f->Printf("| table | row | quantity | ours | paper | ours/paper |\n|---|---|---|---|---|---|\n");
  bool all_weak_ok = true;
  for (const auto& r : rows) {
    f->Printf("| %s | %s | %s | %.3f | %.3f | %.2f |\n", r.table.c_str(), r.key.c_str(), r.quantity.c_str(),
                 r.ours, r.paper, r.ours / r.paper);
    if (r.weak_mean && !(r.ours <= r.paper)) all_weak_ok = false;
  }
  f->Printf("\n## Peers (same data: run 0, case 1, emitters 2-4, height calculated)\n\n");
  f->Printf("| method | mean error (mm) | wall (s) |\n|---|---|---|\n| ceres | %.3f | %.6f |\n", ceres_error,
               ceres_wall_s);
  if (have_ga)
    f->Printf("| ga (DEAP, %d generations, eq. 6 = %.4f mm) | %.3f | %.3f |\n", ga.generations, ga.fitness_mm,
                 ga_error, ga.wall_s);
  f->Printf("| formal | %.3f | %.6f |\n\n", formal_error, formal_wall_s);
  f->Printf("## Targets\n\n");
  f->Printf("- every weak-calibration mean error <= the paper's: %s\n", all_weak_ok ? "met" : "NOT met");
  if (have_ga) {
    f->Printf("- Ceres error <= GA error (%.3f vs %.3f mm): %s\n", ceres_error, ga_error,
                 ceres_error <= ga_error ? "met" : "NOT met");
    f->Printf("- Ceres >= 100x faster than GA (%.0fx): %s\n", ga.wall_s / ceres_wall_s,
                 ga.wall_s / ceres_wall_s >= 100 ? "met" : "NOT met");
  } else {
    f->Printf("- GA peer not run (no --ga-script)\n");
  }
  f->Printf("- weak within 1.2x of formal, same data as the peers (run 0): %.3f / %.3f = %.2f: %s\n",
               ceres_error, formal_error, ceres_error / formal_error,
               ceres_error <= 1.2 * formal_error ? "met" : "NOT met");
  for (HeightMode h : kHeights)
    for (const auto& pr : kPairs) {
      const std::string key = std::string(pr.name) + "," + HeightName(h);
      const double weak = Mean(run_mean[key + ",1"]), ref = table3[key].mean;
      f->Printf("- weak within 1.2x of formal, %s height, emitters %s, case 1 mean of %d runs: %.3f / %.3f = %.2f: %s\n",
                   HeightName(h), pr.name, o.runs, weak, ref, weak / ref, weak <= 1.2 * ref ? "met" : "NOT met");
    }
  f->Printf("- rotation (Table 4) weak, mean over %d runs: %.3f deg (run 0: %.3f; paper %.3f)\n", o.runs,
               Mean(rot_weak_runs), rot_weak.mean, paper(r4, "weak", 0));
  f->Printf("- positions without a fix over all runs: %d\n", failures);
  f->Printf("\nWall time of the whole reproduction: %.1f s. Figure 7 CDF: seed003_fig7_cdf.png "
               "(data seed003_fig7_errors.csv).\n", Seconds(t_start));
  f->Commit();

  if (!o.plot_script.empty()) {
    const std::string command = "/usr/bin/python3 '" + o.plot_script + "' '" + dir + "seed003_fig7_errors.csv' '" +
                                dir + "seed003_fig7_cdf.png'";
    if (std::system(command.c_str()) != 0) std::fprintf(stderr, "vlp reproduce weak-calibration: warning: CDF plot failed\n");
  }
  std::printf("wrote %ssummary.md\n", dir.c_str());
}

}  // namespace vlp::reproduce::weak_calibration
