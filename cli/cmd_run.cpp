// `tradeoff run SCENARIO -o OUT`: the main job. Abstracts the scenario, exports every model
// format, computes the exact Pareto front, builds the schedules sigma_on, sigma_off, "matched"
// (cheapest at least as good as sigma_on) and "tradeoff" (minimum energy with P_targ >= 0.97),
// with several localization modules also each module's sigma_on and trade-off point alone,
// validates each in closed loop, and writes OUT/report.md, CSV/JSON of everything and the
// figures (docs/outputs.md lists every file). Summary on stdout, progress on stderr.
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "abstraction/interval_mdp.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/atomic_file.h"
#include "common/file_bytes.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "exporters/robust_model_writer.h"
#include "solver/objective.h"
#include "solver/pareto_report.h"
#include "solver/prediction_error.h"
#include "solver/schedule.h"
#include "validation/design_points.h"
#include "validation/figures.h"
#include "validation/monte_carlo.h"
#include "validation/run_report.h"
#include "validation/validation_files.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

void write_design_points_csv(const std::vector<DesignPoint>& points, const std::string& path) {
  AtomicFile f(path);
  // The predicted values, then per objective its standard error and 95% interval, then the
  // robust bounds (P_targ's lower, the others' upper); empty where unknown.
  f.stream() << "schedule,feasible,P_targ,P_coll,E_energy,E_energy_loc,E_duration";
  for (Objective o : all_objectives())
    f.stream() << ',' << objective_name(o) << "_se," << objective_name(o) << "_ci95_low," << objective_name(o)
               << "_ci95_high";
  for (Objective o : all_objectives()) f.stream() << ',' << objective_name(o) << "_robust";
  f.stream() << '\n';
  for (const DesignPoint& p : points) {
    f.stream() << p.name << ',' << (p.feasible ? "yes" : "no");
    for (Objective o : all_objectives()) f.stream() << ',' << plain_decimal(p.values.get(o));
    for (Objective o : all_objectives()) {
      const PredictionInterval iv = prediction_interval(o, p.values.get(o), p.standard_error.get(o));
      f.stream() << ',' << plain_decimal_or_empty(p.standard_error.get(o)) << ',' << plain_decimal_or_empty(iv.low) << ','
                 << plain_decimal_or_empty(iv.high);
    }
    for (Objective o : all_objectives()) f.stream() << ',' << plain_decimal_or_empty(p.robust_bound.get(o));
    f.stream() << '\n';
  }
  f.commit();
}

int run_run(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string scenario_path, out_dir;
  AbstractionOptions ab;
  std::uint64_t runs = 10000;
  double tradeoff_p_targ = 0.97;
  bool no_figures = false;
  double beta = kDefaultRobustBeta;
  opts.add_options()
      ("scenario", po::value(&scenario_path)->required(), "scenario YAML file")
      ("output,o", po::value(&out_dir)->required(), "output directory OUT")
      ("runs,R", po::value(&runs)->default_value(10000), "closed-loop validation runs per schedule")
      ("tradeoff-p-targ", po::value(&tradeoff_p_targ)->default_value(0.97),
       "the trade-off schedule: minimum energy with P_targ at least this")
      ("no-figures", po::bool_switch(&no_figures), "write the figure data but do not run gnuplot")
      ("beta", po::value(&beta)->default_value(kDefaultRobustBeta, "0.05"),
       "the robust guarantees hold with confidence 1 - beta (docs/uncertainty.md)");
  add_abstraction_options(opts, ab);
  HeldOutOptions held;
  add_held_out_options(opts, held);
  po::positional_options_description pos;
  pos.add("scenario", 1);
  po::variables_map vm;
  if (!parse_options("run", "SCENARIO -o OUT [options]", opts, pos, args, vm)) return kOk;
  ab.seed_set = vm.count("seed") > 0;
  held.seed_set = vm.count("held-out-seed") > 0;
  if (held.seed_set && !held.enabled) throw InputError("command line", 0, "--held-out-seed", "needs --held-out");
  if (runs == 0) throw InputError("command line", 0, "--runs", "expected at least one run");
  if (!(beta > 0.0 && beta < 1.0)) throw InputError("command line", 0, "--beta", "expected 0 < beta < 1");
  if (!(tradeoff_p_targ >= 0.0 && tradeoff_p_targ <= 1.0))
    throw InputError("command line", 0, "--tradeoff-p-targ", "expected a probability in [0, 1]");

  const auto start = std::chrono::steady_clock::now();
  const Console console(ab.quiet);
  const Scenario sc = load_scenario(scenario_path);
  check_abstraction_memory(sc, ab);
  const std::uint64_t held_seed = held.enabled ? held_out_seed(held, ab.seed_set ? ab.seed : sc.seed) : 0;
  const SimulationSetup setup(sc);
  MonteCarloOptions mc;
  mc.runs = runs;
  mc.seed = ab.seed_set ? ab.seed : sc.seed;
  mc.threads = resolve_threads(ab.threads);
  mc.show_progress = !ab.quiet;
  mc.max_memory_bytes = ab.max_memory_bytes();
  check_validation_memory(sc, setup, mc);  // refused now, not after the abstraction
  // OUT/scenario.yaml is not in the list: it is the scenario's own bytes, so `run OUT/scenario.yaml
  // -o OUT` (a rerun from OUT's copy) rewrites it unchanged.
  OutputGuard guard;
  guard.reads(scenario_path, "the scenario this command reads");
  guard.check_directory(out_dir, "-o",
                        {"scenario.hash", "mdp.json", kHeldOutMdpFile, "model*", "pareto.csv", "pareto.json",
                         "schedules/", "design_points.csv", "validation.json", "validation.csv", "trajectories/",
                         "figures/", "report.md"});
  // Everything is written into a staging folder and moved into OUT at the end: an interrupted
  // run leaves OUT as the previous run left it, not half old and half new.
  StagedDirectory staged(out_dir);
  check_output_reuse(out_dir, sc, ab.force);
  const fs::path out(staged.path());
  write_scenario_stamp(staged.path(), sc);
  write_scenario_copy(staged.path(), scenario_path);
  staged.replace_output_set(mdp_derived_outputs());

  // 1. Abstraction and every model format.
  BuildStats stats;
  const TriangularMdp mdp = abstract_scenario(sc, ab, &stats);
  write_mdp_json(mdp, (out / "mdp.json").string());
  write_all_exports(mdp, sc, out.string(), console, /*robust=*/false);  // written below, with the schedules
  // Said now, before the long validation, and again in report.md.
  Findings found = abstraction_findings(sc, ab, mdp);
  found.print(console);
  std::optional<TriangularMdp> held_mdp;
  if (held.enabled) {
    held_mdp = abstract_held_out(sc, ab, held_seed);
    write_mdp_json(*held_mdp, (out / kHeldOutMdpFile).string());
  }
  const double t_abstract = seconds_since(start);

  // 2. The front and the schedules to validate (every solver call is in compute_design_points).
  const auto t1 = std::chrono::steady_clock::now();
  DesignOptions dopt;
  dopt.tradeoff_min_p_targ = tradeoff_p_targ;
  dopt.beta = beta;
  dopt.threads = resolve_threads(ab.threads);
  DesignAnalysis design = compute_design_points(mdp, scenario_objectives(sc), dopt);
  design.report.scenario_name = sc.name;
  design.report.scenario_hash = sc.source_hash;
  {
    AtomicFile csv((out / "pareto.csv").string());
    write_pareto_csv(design.report, csv.stream());
    csv.commit();
    AtomicFile json((out / "pareto.json").string());
    write_pareto_json(design.report, mdp, json.stream());
    json.commit();
  }
  if (held_mdp)
    for (DesignPoint& p : design.points) p.held_out = predict(*held_mdp, p.schedule);
  fs::create_directories(out / "schedules");
  for (const DesignPoint& p : design.points)
    write_schedule_csv(p.schedule, (out / "schedules" / (p.name + ".csv")).string());
  write_design_points_csv(design.points, (out / "design_points.csv").string());
  // model-robust.prism and model-sched.prism with the validated schedules selectable by `sched`.
  std::vector<exporters::FixedSchedule> fixed;
  for (const DesignPoint& p : design.points)
    fixed.push_back(fixed_schedule(mdp, p.name, policy_from_schedule(mdp, p.schedule)));
  if (const auto& imdp = design.robust_model) exporters::write_robust_files(*imdp, fixed, out.string());
  write_run_schedule_model(mdp, fixed, design.report.front, out.string());
  const double t_solve = seconds_since(t1);

  // 3. Closed-loop validation of each schedule.
  const auto t2 = std::chrono::steady_clock::now();
  std::vector<ValidationResult> results;
  for (const DesignPoint& p : design.points) {
    ValidationResult r = run_monte_carlo(sc, setup, p.schedule, p.values, mc);
    r.predicted_se = p.standard_error;
    r.held_out = p.held_out;
    r.robust_bound = p.robust_bound;
    r.name = p.name;
    r.schedule_file = "schedules/" + p.name + ".csv";
    results.push_back(std::move(r));
  }
  write_validation_outputs(results, sc, out.string());
  const double t_validate = seconds_since(t2);
  {
    const Findings validation = validation_findings(sc, results);
    validation.print(console);
    found.add(validation);
  }

  // 4. Figures and the report.
  FigureSet figures;
  if (no_figures) {
    write_run_figure_data(sc, design.report, results, (out / "figures").string());
  } else {
    figures = make_run_figures(sc, design.report, results, out.string(), out_dir);
  }
  RunReportInput in;
  in.scenario = &sc;
  in.mdp = &mdp;
  in.design = &design;
  in.validation = &results;
  in.warnings = found.warnings;
  for (const std::string& f : figures.files)
    if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") in.figures.push_back(f);
  for (const std::string& f : figures.missing)
    if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") in.missing_figures.push_back(f);
  write_file_atomically((out / "report.md").string(), run_report_markdown(in));
  staged.commit();

  // Summary.
  const ParetoReport& rep = design.report;
  console.out() << fmt::format("{}: {} states, {} particles; {} Pareto vertices; sigma_on {}, sigma_off {}\n", sc.name,
                           mdp.state_count(), mdp.particles(), rep.front.vertices.size(),
                           rep.sigma_on->vertex >= 0 ? "a vertex" : (rep.sigma_on->pareto_optimal ? "Pareto optimal" : "dominated"),
                           rep.sigma_off->vertex >= 0 ? "a vertex" : (rep.sigma_off->pareto_optimal ? "Pareto optimal" : "dominated"));
  for (const ValidationResult& r : results) {
    const auto bad = r.inconsistent();
    auto pm = [&](Objective o) {
      return format_objective(o, r.predicted.get(o)) + "+-" + format_standard_error(o, r.predicted_se.get(o));
    };
    console.out() << fmt::format("  {:<10} P_targ {} (sim {})  P_coll {} (sim {})  E_energy {} J (sim {}){}\n", r.name,
                             pm(Objective::p_targ), format_objective(Objective::p_targ, r.p_targ.estimate),
                             pm(Objective::p_coll), format_objective(Objective::p_coll, r.p_coll.estimate),
                             pm(Objective::e_energy),
                             format_objective(Objective::e_energy, r.energy_j.estimate),
                             bad.empty() ? "" : fmt::format("  [{} inconsistent]", bad.size()));
  }
  for (const std::string& note : figures.notes) console.note(note);
  for (const std::string& w : figures.warnings) console.warning(w);
  console.result() << verdict_line(results) << "\n";
  console.out() << fmt::format("time: abstraction {:.2f} s, front + schedules {:.2f} s, validation {:.2f} s, total {:.2f} s\n",
                           t_abstract, t_solve, t_validate, seconds_since(start));
  console.result() << "wrote " << (fs::path(out_dir) / "report.md").string() << "\n";
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("run", "the whole analysis: abstract, export, front, schedules, validation, report", 5,
                          run_run);

}  // namespace
}  // namespace tradeoff::cli
