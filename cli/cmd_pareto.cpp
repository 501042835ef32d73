// `tradeoff pareto OUT | SCENARIO.yaml -o OUT | MODEL.tra`: the exact Pareto front of the MDP
// with the embedded solver. Prints the paper's table (sigma_on row, every vertex, energy saved)
// and writes OUT/pareto.csv and OUT/pareto.json (docs/solver.md), staged and moved in together.
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <optional>
#include <sstream>

#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "driver/prism_cli_options.h"
#include "driver/prism_pareto_files.h"
#include "exporters/explicit_reader.h"
#include "solver/objective.h"
#include "solver/pareto_front.h"
#include "solver/pareto_report.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

bool has_extension(const std::string& path, std::initializer_list<const char*> exts) {
  const std::string e = fs::path(path).extension().string();
  for (const char* x : exts)
    if (e == x) return true;
  return false;
}

TriangularMdp read_explicit_checked(const std::string& path, std::optional<exporters::ExplicitReadInfo>* info,
                                    std::size_t max_memory_bytes) {
  exporters::ExplicitReadInfo read;
  TriangularMdp mdp = exporters::read_explicit_model(path, &read, max_memory_bytes);
  *info = std::move(read);
  return mdp;
}

int run_pareto(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string input, out_dir, objectives_text, scenario_path;
  double tolerance = 1e-9, min_p_targ = 0.0;
  AbstractionOptions ab;
  std::string solver = "embedded";
  PrismOptions prism;
  opts.add_options()
      ("solver", po::value(&solver)->default_value("embedded"),
       "embedded (exact, default) or prism-games (an external PRISM-games; docs/prism-driver.md)")
      ("input", po::value(&input)->required(),
       "OUT (with mdp.json, or explicit model.tra), a scenario YAML, an mdp.json or a .tra file")
      ("output,o", po::value(&out_dir), "output directory (default: the input directory)")
      ("objectives", po::value(&objectives_text),
       "2 to 4 of P_targ,P_coll,E_energy,E_energy_loc,E_duration (default: the scenario's, else "
       "P_targ,P_coll,E_energy)")
      ("scenario", po::value(&scenario_path), "scenario YAML whose `objectives` (and model) set the default")
      ("tolerance", po::value(&tolerance)->default_value(1e-9),
       "facet proof tolerance in normalized objective units (docs/solver.md)")
      ("min-p-targ", po::value(&min_p_targ)->default_value(0.0),
       "table only: list the vertices with P_targ at least this (the files keep all)");
  add_abstraction_options(opts, ab);
  add_prism_options(opts, prism);
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  if (!parse_options("pareto", "OUT | SCENARIO.yaml -o OUT | MODEL.tra [options]", opts, pos, args, vm))
    return kOk;
  ab.seed_set = vm.count("seed") > 0;
  if (solver != "embedded" && solver != "prism-games")
    throw InputError("command line", 0, "--solver", "expected embedded or prism-games, got \"" + solver + "\"");
  check_prism_options(prism);
  if (!(tolerance > 0.0 && tolerance < 1e-2))
    throw InputError("command line", 0, "--tolerance", "expected a value in (0, 0.01)");

  const Console console(ab.quiet);
  std::optional<Scenario> scenario;
  if (!scenario_path.empty()) scenario = load_scenario(scenario_path);
  TriangularMdp mdp;
  std::optional<exporters::ExplicitReadInfo> explicit_info;
  std::error_code ec;
  // OUT is locked, its inputs read and its new files staged, then moved in together.
  std::optional<StagedDirectory> staged;
  OutputGuard guard;
  guard.reads(scenario_path, "the scenario this command reads (--scenario)");
  const std::vector<std::string> writes = {"pareto.csv", "pareto.json", "prism/"};
  // The model read (mdp.json, or an explicit model.tra) is checked against OUT before OUT is locked.
  auto guard_model = [&](const std::string& model, const std::string& role) {
    guard.reads(model, role);
    guard.check_directory(out_dir, "-o", writes);
    OutputGuard::check_same_mdp(out_dir, "-o", model, "its Pareto front (pareto.json)");
  };
  if (fs::is_directory(input, ec)) {
    if (out_dir.empty()) out_dir = input;
    const fs::path json = fs::path(input) / "mdp.json";
    if (fs::exists(json, ec))
      guard_model(json.string(), "the MDP this command reads");
    else
      guard_model((fs::path(input) / "model.tra").string(), "the explicit model this command reads");
    staged.emplace(out_dir);
    if (fs::exists(json, ec)) {
      mdp = read_mdp_json(json.string(), ab.max_memory_bytes());
    } else if (fs::exists(fs::path(input) / "model.tra", ec)) {
      mdp = read_explicit_checked(input, &explicit_info, ab.max_memory_bytes());
    } else {
      throw InputError(input, 0, "", "holds neither mdp.json (run `tradeoff abstract` first) nor model.tra");
    }
  } else if (has_extension(input, {".yaml", ".yml"})) {
    if (out_dir.empty()) throw InputError("command line", 0, "-o", "a scenario needs -o OUT for the results");
    scenario = load_scenario(input);
    check_abstraction_memory(*scenario, ab);
    guard.reads(input, "the scenario this command reads");
    guard.check_directory(out_dir, "-o", {"scenario.hash", "mdp.json", "pareto.csv", "pareto.json", "prism/"});
    staged.emplace(out_dir);
    check_output_reuse(out_dir, *scenario, ab.force);
    write_scenario_stamp(staged->path(), *scenario);
    write_scenario_copy(staged->path(), input);
    staged->replace_output_set(mdp_derived_outputs());
    BuildStats stats;
    mdp = abstract_scenario(*scenario, ab, &stats);
    write_mdp_json(mdp, (fs::path(staged->path()) / "mdp.json").string());
    print_abstraction_summary(console.out(), *scenario, mdp, stats);
    abstraction_findings(*scenario, ab, mdp).print(console);
  } else if (has_extension(input, {".tra", ".json"})) {
    // A model file: the results go beside it unless -o says otherwise.
    if (out_dir.empty()) out_dir = fs::path(input).parent_path().string();
    if (out_dir.empty()) out_dir = ".";
    guard_model(input, has_extension(input, {".tra"}) ? "the explicit model this command reads" : "the MDP this command reads");
    staged.emplace(out_dir);
    if (has_extension(input, {".tra"}))
      mdp = read_explicit_checked(input, &explicit_info, ab.max_memory_bytes());
    else
      mdp = read_mdp_json(input, ab.max_memory_bytes());
  } else {
    throw InputError(input, 0, "", "expected an output directory, a scenario (.yaml), mdp.json or a .tra file");
  }
  const fs::path staging(staged->path());

  std::vector<Objective> objectives;
  if (!objectives_text.empty())
    objectives = parse_objective_list(objectives_text, "command line", "--objectives");
  else if (scenario)
    objectives = scenario_objectives(*scenario);
  else
    objectives = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

  // An objective over a reward structure that no .trew file gave would be 0 for every schedule.
  if (explicit_info)
    for (Objective o : objectives) {
      const char* reward = o == Objective::e_energy       ? "energy"
                           : o == Objective::e_energy_loc ? "energy_loc"
                           : o == Objective::e_duration   ? "duration"
                                                          : nullptr;
      const auto& read = explicit_info->rewards_read;
      if (reward && std::find(read.begin(), read.end(), reward) == read.end())
        throw InputError(explicit_info->tra_path, 0, "--objectives",
                         std::string(objective_name(o)) + " needs the reward structure \"" + reward +
                             "\", which no .trew file next to it gives; expected a file whose first line is "
                             "# Reward structure \"" + reward + "\" (or named MODEL-" + reward + ".trew)");
    }

  if (solver == "prism-games") {
    PrismParetoResult games = prism_games_pareto(mdp, objectives, prism, out_dir, 0.0);
    sort_vertices(games);
    console.out() << prism_pareto_table(games);
    AtomicFile csv((staging / "pareto.csv").string());
    write_prism_pareto_csv(games, csv.stream());
    AtomicFile json((staging / "pareto.json").string());
    write_prism_pareto_json(games, json.stream());
    csv.commit();
    json.commit();
    staged->commit();
    console.result() << "wrote " << (fs::path(out_dir) / "pareto.csv").string() << " and pareto.json (log: "
              << games.log_path << ")\n";
    return kOk;
  }

  ParetoOptions options;
  options.tolerance = tolerance;
  options.threads = resolve_threads(ab.threads);
  ParetoReport report = make_pareto_report(mdp, compute_pareto_front(mdp, objectives, options));

  console.out() << pareto_table(report, min_p_targ);
  console.out() << fmt::format("solved in {:.3f} s: {} weight queries, {} hull rounds, {} states\n",
                           report.front.stats.time_s, report.front.stats.oracle_calls,
                           report.front.stats.hull_rounds, mdp.state_count());
  {
    AtomicFile csv((staging / "pareto.csv").string());
    write_pareto_csv(report, csv.stream());
    AtomicFile json((staging / "pareto.json").string());
    write_pareto_json(report, mdp, json.stream());
    csv.commit();
    json.commit();
  }
  staged->commit();
  console.result() << "wrote " << (fs::path(out_dir) / "pareto.csv").string() << " and "
            << (fs::path(out_dir) / "pareto.json").string() << "\n";
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("pareto", "exact Pareto front of the MDP (OUT/pareto.csv, pareto.json)", 30,
                          run_pareto);

}  // namespace
}  // namespace tradeoff::cli
