// Default when PRISM's strategy misses a constraint (docs/prism-driver.md): keep it, warn with
// the margins, exit 0. The misses come from the 6 digits of the adversary file (about 1e-8), far
// below the abstraction's own error bars, and the user asked for PRISM's strategy; --repair
// asks for the exact LP's instead.
#include "cli/schedule_prism.h"

#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "cli/console.h"
#include "cli/pipeline.h"
#include "common/bounded_json.h"
#include "common/input_error.h"
#include "driver/adversary_import.h"
#include "driver/prism_solver.h"
#include "solver/constraint_check.h"
#include "solver/off_path.h"
#include "solver/pareto_report.h"

namespace tradeoff::cli {

ScheduleFromPrism schedule_by_prism_lp(const TriangularMdp& mdp, const Query& query, const PrismOptions& options,
                                       const std::string& out_dir, bool repair, const Console& console) {
  ScheduleFromPrism result;
  const PrismQueryResult pr = prism_lp_schedule(mdp, query, options, out_dir);
  console.out() << fmt::format("{} (-lp): {}\n", pr.solver, pr.property);
  if (pr.status == QueryStatus::infeasible) {
    console.result() << "PRISM: the constraints cannot be met; no schedule written (log: " << pr.log_path << ")\n";
    return result;
  }
  if (query.optimize)
    console.out() << fmt::format("PRISM's value {}, its strategy evaluates on our MDP to {}\n",
                             plain_decimal(pr.prism_value), plain_decimal(pr.evaluated.get(*query.optimize)));
  result.written = true;
  result.policy = pr.policy;
  result.what = "PRISM's LP strategy for " + pr.property;
  result.comment = fmt::format("# solver: {}, -lp; property: {}; PRISM's value: {}\n", pr.solver, pr.property,
                               plain_decimal(pr.prism_value));
  const std::vector<ConstraintMiss> misses = missed_constraints(query.constraints, pr.evaluated);
  if (misses.empty()) return result;
  std::string missed;
  for (const ConstraintMiss& m : misses) {
    Console::warning("PRISM's strategy, evaluated on our MDP, misses a constraint: " + miss_text(m) +
                     " (the adversary file holds 6 significant digits)");
    missed += fmt::format("{}{} by {:.2g}", missed.empty() ? "" : ", ", constraint_text(m.constraint), m.shortfall);
  }
  if (!repair) {
    Console::warning("kept PRISM's strategy; --repair writes the embedded exact LP's schedule for the same query");
    result.comment += "# check: evaluated on the MDP it misses " + missed + "\n";
    return result;
  }
  const QueryResult exact = solve_query(mdp, query);
  if (exact.status != QueryStatus::optimal) {
    Console::warning("--repair: the embedded exact LP finds the query infeasible (" + exact.message +
                     "); kept PRISM's strategy");
    result.comment += "# check: evaluated on the MDP it misses " + missed + "\n";
    return result;
  }
  const Policy repaired = with_canonical_off_path(mdp, exact.policy);
  const std::vector<ConstraintMiss> still = missed_constraints(query.constraints, evaluate_policy(mdp, repaired));
  for (const ConstraintMiss& m : still) Console::warning("the embedded LP's schedule misses too: " + miss_text(m));
  console.result() << fmt::format("repaired: writing the embedded exact LP's schedule for the same query instead of "
                           "PRISM's ({}{})\n",
                           exact.message, still.empty() ? "; every constraint met" : "");
  result.policy = repaired;
  result.what = "the embedded exact LP (repairing PRISM's LP strategy, which missed " + missed + ")";
  result.comment = fmt::format("# solver: embedded LP, repairing {}'s -lp strategy for {}, which missed {}\n",
                               pr.solver, pr.property, missed);
  return result;
}

void require_front_with_schedules(const std::string& out_dir, const std::string& option) {
  const std::string pj = (std::filesystem::path(out_dir) / "pareto.json").string();
  std::ifstream in(pj);
  if (!in) return;  // no front written: the embedded one is computed
  check_json_file_memory(pj, memory_cap_bytes(0));
  const nlohmann::json root = parse_bounded_json<nlohmann::json>(in, pj);
  if (!root.contains("solver") || !root["solver"].is_string() || root["solver"] == "embedded") return;
  throw InputError(pj, 0, "solver",
                   fmt::format("the front there is {}'s, whose vertices have no schedules (it exports no "
                               "multi-objective strategies), so {} has none to write. Run `tradeoff pareto {}` for "
                               "the embedded front with its schedules, or ask PRISM for a strategy at a vertex's "
                               "values: `tradeoff schedule {} --solver prism --minimize E_energy --subject-to "
                               "\"P_targ>=...,P_coll<=...\"`",
                               root["solver"].get<std::string>(), option, out_dir, out_dir));
}

ScheduleFromPrism schedule_from_adversary(const TriangularMdp& mdp, const std::string& adversary_path,
                                          const std::string& states_path, const Console& console) {
  const ImportedAdversary imported = import_adversary(mdp, adversary_path, states_path);
  const std::string name = std::filesystem::path(adversary_path).filename().string();
  console.out() << fmt::format("adversary {}: {}; {} MDP states with lines, {} without (first choice)\n", adversary_path,
                           imported.mapping, imported.strategy.states_with_lines, imported.strategy.states_filled);
  ScheduleFromPrism result;
  result.written = true;
  result.policy = imported.strategy.policy;
  result.what = "PRISM adversary " + adversary_path;
  result.comment = fmt::format("# from adversary: {} ({})\n", name,
                               states_path.empty() ? "PRISM's indices as state ids"
                                                   : "indices mapped through " +
                                                         std::filesystem::path(states_path).filename().string());
  return result;
}

}  // namespace tradeoff::cli
