// `tradeoff simulate OUT --schedule FILE [--schedule FILE ...] [--runs R] [--seed S] [-o DIR]`:
// the closed-loop Monte-Carlo validation of schedules (schedule.csv files) on the continuous
// system of OUT's scenario, beside the values the MDP (OUT/mdp.json) predicts. Writes
// DIR/validation.json, DIR/validation.csv and DIR/trajectories/<name>.dat (staged, moved in
// together); DIR is OUT, or OUT/simulate where OUT holds `run`'s report, whose validation it
// shows and which simulate leaves as it was. Prints the table.
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <optional>

#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "solver/robust_values.h"
#include "solver/pareto_report.h"
#include "solver/prediction_error.h"
#include "solver/schedule.h"
#include "validation/monte_carlo.h"
#include "validation/validation_files.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

int run_simulate(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string out_dir, scenario_path, dest_dir;
  std::vector<std::string> schedule_files;
  std::uint64_t runs = 10000, seed = 0;
  unsigned threads = 0;
  double max_memory_mb = 0;
  bool quiet = false, held_out = false;
  opts.add_options()
      ("out", po::value(&out_dir)->required(), "output directory OUT holding mdp.json")
      ("schedule", po::value(&schedule_files)->required(), "schedule.csv to validate (repeatable)")
      ("output,o", po::value(&dest_dir),
       "directory for validation.json, validation.csv and trajectories/ (default: OUT, or OUT/simulate when OUT "
       "holds run's report.md, so that run's validation stays as the report shows it)")
      ("runs,R", po::value(&runs)->default_value(10000), "closed-loop runs per schedule")
      ("seed", po::value(&seed), "random seed (default: the scenario's)")
      ("scenario", po::value(&scenario_path), "scenario YAML (default: OUT/scenario.yaml)")
      ("threads,j", po::value(&threads)->default_value(0), "worker threads (0 = every core; at most 1024)")
      ("max-memory", po::value(&max_memory_mb)->default_value(0),
       "refuse to allocate more than this many MiB (0 = half of physical memory)")
      ("held-out", po::bool_switch(&held_out),
       "also evaluate the schedules on OUT/mdp-held-out.json (from `run` / `abstract --held-out`)")
      ("quiet,q", po::bool_switch(&quiet), "only warnings, errors, the verdict and what was written (docs/outputs.md)");
  po::positional_options_description pos;
  pos.add("out", 1);
  po::variables_map vm;
  if (!parse_options("simulate", "OUT --schedule FILE [--schedule FILE ...] [options]", opts, pos, args, vm))
    return kOk;
  if (runs == 0) throw InputError("command line", 0, "--runs", "expected at least one run");
  const std::size_t memory_cap = memory_cap_bytes(max_memory_mb);
  if (scenario_path.empty()) scenario_path = (fs::path(out_dir) / "scenario.yaml").string();
  std::error_code ec;
  if (!fs::exists(scenario_path, ec))
    throw InputError(scenario_path, 0, "", "scenario not found (give --scenario FILE)");
  const fs::path json = fs::path(out_dir) / "mdp.json";
  if (!fs::exists(json, ec)) throw InputError(json.string(), 0, "", "not found (run `tradeoff abstract` first)");
  const Console console(quiet);
  // run's validation.json and trajectories are what its report.md shows; a later simulation goes
  // beside them, not over them, unless -o says otherwise.
  const bool beside_run = dest_dir.empty() && fs::exists(fs::path(out_dir) / "report.md", ec);
  if (dest_dir.empty()) dest_dir = beside_run ? (fs::path(out_dir) / "simulate").string() : out_dir;
  OutputGuard guard;
  guard.reads(json.string(), "the MDP this command reads");
  guard.reads(scenario_path, "the scenario this command reads");
  for (const std::string& file : schedule_files) guard.reads(file, "a schedule this command reads (--schedule)");
  if (held_out) guard.reads((fs::path(out_dir) / kHeldOutMdpFile).string(), "the held-out MDP this command reads");
  guard.check_directory(dest_dir, vm.count("output") ? "-o" : "OUT", {"validation.json", "validation.csv", "trajectories/"});
  // OUT is locked while it is read, DIR (if another) while its new files are staged, then moved in
  // together (docs/reliability.md).
  std::optional<StagedDirectory> out_lock;
  if (!fs::exists(dest_dir, ec) || !fs::equivalent(dest_dir, out_dir, ec)) out_lock.emplace(out_dir);
  StagedDirectory staged(dest_dir);
  const Scenario sc = load_scenario(scenario_path);
  const TriangularMdp mdp = read_mdp_json(json.string(), memory_cap);
  if (!mdp.provenance().scenario_hash.empty() && mdp.provenance().scenario_hash != sc.source_hash)
    throw InputError(scenario_path, 0, "", "is not the scenario OUT/mdp.json was built from (hash " +
                                               mdp.provenance().scenario_hash + ")");

  const SimulationSetup setup(sc);
  MonteCarloOptions mc;
  mc.runs = runs;
  mc.seed = vm.count("seed") ? seed : sc.seed;
  mc.threads = resolve_threads(threads);
  mc.show_progress = !quiet;
  mc.max_memory_bytes = memory_cap;
  check_validation_memory(sc, setup, mc);  // before any run is allocated
  // Every schedule is read and checked against the MDP (each row's actions offered there)
  // before the first closed-loop run.
  std::vector<Schedule> schedules;
  std::vector<Prediction> predicted;
  for (const std::string& file : schedule_files) {
    schedules.push_back(read_schedule_csv(file));
    const Schedule& schedule = schedules.back();
    if (schedule.waypoints() != mdp.waypoints())
      throw InputError(file, 0, "i", fmt::format("the schedule has {} decision points, the MDP {}",
                                                 schedule.waypoints(), mdp.waypoints()));
    predicted.push_back(predict(mdp, schedule));
  }
  std::vector<Prediction> held_predictions;
  if (held_out) {
    const TriangularMdp held = read_held_out_mdp(out_dir, mdp, memory_cap);
    for (const Schedule& s : schedules) held_predictions.push_back(predict(held, s));
  }
  const std::optional<IntervalMdp> imdp = interval_mdp_if_possible(mdp, kDefaultRobustBeta);
  std::vector<ValidationResult> results;
  for (std::size_t k = 0; k < schedule_files.size(); ++k) {
    const std::string& file = schedule_files[k];
    ValidationResult r = run_monte_carlo(sc, setup, schedules[k], predicted[k].value, mc);
    r.predicted_se = predicted[k].se;
    if (held_out) r.held_out = held_predictions[k];
    if (imdp) r.robust_bound = robust_bounds(*imdp, policy_from_schedule(mdp, schedules[k]));
    r.name = fs::path(file).stem().string();
    r.schedule_file = file;
    results.push_back(std::move(r));
  }
  write_validation_outputs(results, sc, staged.path());
  staged.commit();
  console.out() << validation_table(results);
  validation_findings(sc, results).print(console);
  console.result() << verdict_line(results) << "\n";
  console.result() << fmt::format("wrote {}\n", (fs::path(dest_dir) / "validation.json").string());
  if (beside_run)
    console.note(fmt::format("{} is run's validation, which report.md shows, and stays as it was; -o {} writes over it",
                             (fs::path(out_dir) / "validation.json").string(), out_dir));
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("simulate",
                          "closed-loop Monte-Carlo validation of schedules (OUT/validation.json; OUT/simulate/ after run)",
                          50, run_simulate);

}  // namespace
}  // namespace tradeoff::cli
