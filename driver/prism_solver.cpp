// Export, run, parse. The model files are written by the exporters into the run directory so
// that each run is self-contained: a person can rerun the logged command line there by hand.
#include "driver/prism_solver.h"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "common/input_error.h"
#include "driver/adversary_import.h"
#include "driver/prism_explicit_files.h"
#include "driver/prism_properties.h"
#include "driver/prism_results.h"
#include "driver/prism_strategy.h"
#include "exporters/prism_model_writer.h"
#include "solver/off_path.h"

namespace tradeoff {
namespace fs = std::filesystem;
namespace {

std::string join_objectives(const std::vector<Objective>& objectives) {
  std::string s;
  for (Objective o : objectives) s += (s.empty() ? "" : "-") + std::string(objective_name(o));
  return s;
}

std::string path_in(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

PrismQueryResult run_query(const TriangularMdp& mdp, const Query& query,
                           const PrismOptions& options, const std::string& out_dir, bool lp,
                           const std::string& run_name) {
  PrismQueryResult result;
  result.property = multi_query_property(query);
  result.method = lp ? "lp" : "value iteration";
  PrismInstallation prism = locate(PrismProgram::prism, options, out_dir);
  result.run_dir = prepare_run_directory(
      out_dir, run_name.empty() ? query_run_name(lp ? "lp" : "vi", query) : run_name);
  exporters::write_prism_model(mdp, path_in(result.run_dir, "model.prism"),
                               exporters::PrismModelType::mdp);
  std::vector<std::string> args = {"model.prism", "-pf", result.property};
  if (lp) {
    result.adversary_path = path_in(result.run_dir, "adversary.tra");
    result.states_path = path_in(result.run_dir, "states.sta");
    args.insert(args.end(), {"-s", "-lp", "-exportadv", "adversary.tra", "-exportstates",
                             "states.sta"});
  }
  PrismRun run = run_prism(prism, result.run_dir, args, options);
  result.log_path = run.log_path;
  result.elapsed_s = run.process.elapsed_s;
  result.solver = run.log.program_and_version();
  PrismValue value = single_result(run.log, run.log_path);
  result.prism_value = value.number;
  bool feasible = value.kind == PrismValue::Kind::boolean ? value.number != 0.0
                                                          : !value.infeasible();
  result.status = feasible ? QueryStatus::optimal : QueryStatus::infeasible;
  if (lp && feasible) {
    AdversaryFile adversary = read_adversary(result.adversary_path);
    StatesFile states = read_states(result.states_path);
    check_adversary_against_mdp(mdp, adversary, result.adversary_path, states, result.states_path);
    PrismStrategy strategy =
        policy_from_adversary(mdp, adversary, result.adversary_path, states, result.states_path);
    result.has_strategy = true;
    result.policy = with_canonical_off_path(mdp, strategy.policy);
    result.states_filled = strategy.states_filled;
    result.evaluated = evaluate_policy(mdp, result.policy);
    if (mdp.is_triangular()) result.schedule = schedule_from_policy(mdp, result.policy);
  }
  return result;
}

}  // namespace

PrismParetoResult prism_games_pareto(const TriangularMdp& mdp,
                                     const std::vector<Objective>& objectives,
                                     const PrismOptions& options, const std::string& out_dir,
                                     double pareto_epsilon) {
  if (objectives.size() < 2) {
    throw InputError("command line", 0, "--objectives",
                     "a Pareto set needs at least two objectives");
  }
  PrismParetoResult result;
  result.objectives = objectives;
  result.pareto_epsilon = pareto_epsilon;
  result.property = games_pareto_property(objectives);
  PrismInstallation games = locate(PrismProgram::prism_games, options, out_dir);
  result.run_dir = prepare_run_directory(out_dir, "games-pareto-" + join_objectives(objectives));
  exporters::write_prism_model(mdp, path_in(result.run_dir, "model-games.prism"),
                               exporters::PrismModelType::smg);
  PrismRun run = run_prism(games, result.run_dir,
                           {"model-games.prism", "-pf", result.property, "-pareto",
                            "-paretoepsilon", fmt::format("{:g}", pareto_epsilon)},
                           options);
  result.log_path = run.log_path;
  result.elapsed_s = run.process.elapsed_s;
  result.solver = run.log.program_and_version();
  GamesParetoSet set =
      parse_games_pareto_set(read_text_file(run.log_path, "PRISM-games log"), run.log_path);
  if (set.vertices.front().size() != objectives.size()) {
    throw InputError(run.log_path, 0, "Pareto set",
                     fmt::format("vertices with {} values for {} objectives",
                                 set.vertices.front().size(), objectives.size()));
  }
  for (const auto& v : set.vertices) {
    ObjectiveValues values;
    for (std::size_t k = 0; k < objectives.size(); ++k) values.set(objectives[k], v[k]);
    result.vertices.push_back(values);
  }
  result.rays = std::move(set.rays);
  return result;
}

PrismQueryResult prism_lp_schedule(const TriangularMdp& mdp, const Query& query,
                                   const PrismOptions& options, const std::string& out_dir,
                                   const std::string& run_name) {
  return run_query(mdp, query, options, out_dir, true, run_name);
}

PrismQueryResult prism_query_value(const TriangularMdp& mdp, const Query& query,
                                   const PrismOptions& options, const std::string& out_dir,
                                   const std::string& run_name) {
  return run_query(mdp, query, options, out_dir, false, run_name);
}

Query point_query(const std::vector<Objective>& objectives, const ObjectiveValues& point,
                  Objective optimize) {
  Query q;
  q.optimize = optimize;
  q.maximize = is_maximized(optimize);
  for (Objective o : objectives) {
    if (o == optimize) continue;
    const double v = point.get(o);
    const double slack = 1e-9 * std::max(1.0, std::abs(v));
    q.constraints.push_back(is_maximized(o) ? Constraint{o, Relation::at_least, v - slack}
                                            : Constraint{o, Relation::at_most, v + slack});
  }
  return q;
}

std::string query_run_name(const std::string& prefix, const Query& query) {
  std::string name = prefix;
  if (query.optimize) {
    name += fmt::format("-{}-{}", query.maximize ? "max" : "min", objective_name(*query.optimize));
  } else {
    name += "-feasible";
  }
  for (const Constraint& c : query.constraints) {
    name += fmt::format("-{}_{}_{:g}", objective_name(c.objective),
                        c.relation == Relation::at_least ? "ge" : "le", c.bound);
  }
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') {
      ch = '_';
    }
  }
  return name;
}

}  // namespace tradeoff
