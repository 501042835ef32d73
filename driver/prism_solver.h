// The external solvers behind `--solver prism-games` and `--solver prism`: each call exports
// the MDP into its own run directory OUT/prism/<run>/, runs the real program there, and parses
// the answer into our types, recording the program and version that produced it.
//  - prism_games_pareto: PRISM-games' Pareto set for 2-4 objectives (vertices; no strategies:
//    PRISM-games cannot export them for multi-objective queries).
//  - prism_lp_schedule: PRISM's LP method on a constrained query; its randomized adversary
//    becomes our Policy/Schedule and is evaluated on our MDP beside PRISM's own value.
//  - prism_query_value: the same query by PRISM's default method (value iteration), value only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "driver/prism_run.h"
#include "solver/objective.h"
#include "solver/policy.h"
#include "solver/query.h"
#include "solver/schedule.h"

namespace tradeoff {

struct PrismParetoResult {
  std::string solver;  // "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)", from the run's banner
  std::vector<Objective> objectives;
  // One entry per vertex, in PRISM-games' printed order: the objectives' values (4 decimals as
  // printed, P_targ as a probability); objectives not asked for are 0.
  std::vector<ObjectiveValues> vertices;
  std::vector<std::vector<double>> rays;  // directions of unboundedness, objective order
  double pareto_epsilon = 0.0;
  std::string property;
  std::string run_dir, log_path;
  double elapsed_s = 0.0;
};

// Runs PRISM-games with -pareto -paretoepsilon `pareto_epsilon` (0: exact vertices, up to the
// 4 printed decimals). Throws ExternalError (program missing or failing, naming the log) and
// InputError (output that cannot be parsed, naming the log and line).
PrismParetoResult prism_games_pareto(const TriangularMdp& mdp,
                                     const std::vector<Objective>& objectives,
                                     const PrismOptions& options, const std::string& out_dir,
                                     double pareto_epsilon = 0.0);

struct PrismQueryResult {
  std::string solver;    // "PRISM 4.10.2-dev"
  std::string property;  // the multi(...) property given to PRISM
  std::string method;    // "lp" or "value iteration"
  QueryStatus status = QueryStatus::infeasible;  // infeasible: PRISM printed NaN (or false)
  double prism_value = 0.0;  // PRISM's Result (NaN if infeasible; 1/0 for feasibility queries)
  // prism_lp_schedule only, status optimal: the adversary as a Policy (checked line by line
  // against the MDP, driver/adversary_import.h; off-path states by solver/off_path.h), its (i, j)
  // view for a triangular MDP, and its objective values evaluated on our MDP by a forward pass.
  bool has_strategy = false;
  Policy policy;
  std::optional<Schedule> schedule;
  ObjectiveValues evaluated;
  std::size_t states_filled = 0;  // see PrismStrategy
  std::string run_dir, log_path, adversary_path, states_path;
  double elapsed_s = 0.0;
};

// `-s -lp -exportadv adversary.tra -exportstates states.sta` on multi_query_property(query).
// `run_name` names the run directory (default: query_run_name("lp", query)).
PrismQueryResult prism_lp_schedule(const TriangularMdp& mdp, const Query& query,
                                   const PrismOptions& options, const std::string& out_dir,
                                   const std::string& run_name = "");

// The query with PRISM's default engine and method; no strategy.
PrismQueryResult prism_query_value(const TriangularMdp& mdp, const Query& query,
                                   const PrismOptions& options, const std::string& out_dir,
                                   const std::string& run_name = "");

// The query whose answer is the point `point` of a front: optimize `optimize` (in its own sense)
// with every other objective constrained at the point's value, relaxed by 1e-9 (relative, at
// least absolute) so that rounding cannot make the boundary point infeasible for PRISM's LP.
Query point_query(const std::vector<Objective>& objectives, const ObjectiveValues& point,
                  Objective optimize);

// A deterministic run name for a query, e.g. "lp-min-E_energy-P_targ_ge_0.99-P_coll_le_0.01".
std::string query_run_name(const std::string& prefix, const Query& query);

}  // namespace tradeoff
