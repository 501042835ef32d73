// `tradeoff crosscheck OUT`: runs the embedded solver and the real PRISM-games / PRISM on the
// same MDP (OUT/mdp.json) and prints them side by side — every embedded Pareto vertex with its
// nearest PRISM-games vertex, and constrained queries by our LP against PRISM's LP and value
// iteration (with PRISM's LP adversary evaluated on our MDP). Exit 1 when anything differs
// beyond the stated tolerances. The report is also written to OUT/prism/crosscheck.txt
// (crosscheck-prism.txt / crosscheck-prism-games.txt with --only).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "abstraction/interval_mdp.h"
#include "abstraction/mdp_json.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/pipeline.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "driver/crosscheck.h"
#include "driver/prism_cli_options.h"
#include "driver/prism_robust.h"
#include "driver/prism_solver.h"
#include "solver/objective.h"
#include "solver/pareto_front.h"
#include "solver/pareto_report.h"
#include "solver/policy.h"
#include "solver/query.h"
#include "solver/reference_schedules.h"
#include "solver/robust_values.h"
#include "solver/schedule.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt::format("{:.6f}", v);
}

std::string signed_number(double v) { return fmt::format("{:+.2e}", v); }

// The default queries, chosen from the embedded front so that they are feasible and not
// trivial: the best P_targ alone, and the least energy for a P_targ halfway between the
// front's extremes with P_coll no worse than the front's worst.
std::vector<Query> default_queries(const ParetoFront& front) {
  std::vector<Query> queries;
  const auto& objs = front.objectives;
  auto has = [&](Objective o) { return std::find(objs.begin(), objs.end(), o) != objs.end(); };
  if (has(Objective::p_targ)) {
    Query q;
    q.optimize = Objective::p_targ;
    q.maximize = true;
    queries.push_back(q);
  }
  if (has(Objective::e_energy) && has(Objective::p_targ) && !front.vertices.empty()) {
    double lo = 1.0, hi = 0.0, coll = 0.0;
    for (const auto& v : front.vertices) {
      lo = std::min(lo, v.values.p_targ);
      hi = std::max(hi, v.values.p_targ);
      coll = std::max(coll, v.values.p_coll);
    }
    Query q;
    q.optimize = Objective::e_energy;
    // Rounded down to 4 decimals so the property text stays readable.
    q.constraints.push_back({Objective::p_targ, Relation::at_least,
                             std::floor((lo + hi) / 2 * 1e4) / 1e4});
    if (has(Objective::p_coll)) {
      q.constraints.push_back({Objective::p_coll, Relation::at_most, std::ceil(coll * 1e4) / 1e4});
    }
    queries.push_back(q);
  }
  return queries;
}

void print_front_comparison(std::ostream& out, const ParetoComparison& cmp,
                            const ParetoFront& front, const PrismParetoResult& games) {
  out << fmt::format("Pareto vertices: {} embedded (exact), {} PRISM-games ({}, -paretoepsilon "
                     "{:g}, {:.2f} s)\n",
                     front.vertices.size(), games.vertices.size(), games.solver,
                     games.pareto_epsilon, games.elapsed_s);
  out << fmt::format("tolerance per objective: |PRISM-games - embedded| <= {} (4 printed "
                     "decimals, iterative precision)\n",
                     cmp.tolerance.text());
  std::string header = fmt::format("{:>4} {:>4}", "emb", "pg");
  for (Objective o : cmp.objectives) {
    header += fmt::format(" | {:>14} {:>14} {:>10}", std::string(objective_name(o)) + " emb",
                          std::string(objective_name(o)) + " pg", "diff");
  }
  out << header << " | ok\n";
  for (const auto& row : cmp.rows) {
    std::string line = fmt::format("{:>4} {:>4}", row.embedded >= 0 ? std::to_string(row.embedded + 1) : "-",
                                   row.prism >= 0 ? std::to_string(row.prism + 1) : "-");
    for (std::size_t k = 0; k < cmp.objectives.size(); ++k) {
      std::string e = row.embedded_values.empty() ? "-" : number(row.embedded_values[k]);
      std::string p = row.prism_values.empty() ? "-" : number(row.prism_values[k]);
      std::string d = row.difference.empty() ? "-" : signed_number(row.difference[k]);
      line += fmt::format(" | {:>14} {:>14} {:>10}", e, p, d);
    }
    std::string verdict = row.within ? "ok" : (row.embedded < 0 ? "EXTRA" : "DIFFERS");
    out << line << " | " << verdict << "\n";
  }
  out << fmt::format("front: {}\n\n", cmp.agree ? "agrees" : "DIFFERS");
}

void print_query_comparisons(std::ostream& out, const std::vector<QueryComparison>& rows,
                             const std::string& prism_solver) {
  out << fmt::format("Queries: embedded LP (GLPK, exact model) vs {}\n", prism_solver);
  out << fmt::format("{:<48} {:<16} {:>14} {:>14} {:>10} {:>22} | ok\n", "query", "PRISM method",
                     "embedded", "PRISM", "diff", "tolerance");
  for (const auto& r : rows) {
    std::string e = r.embedded_feasible ? number(r.embedded_value) : "infeasible";
    std::string p = r.prism_feasible ? number(r.prism_value) : "infeasible";
    std::string d = r.embedded_feasible && r.prism_feasible ? signed_number(r.prism_value - r.embedded_value) : "-";
    bool value_ok = r.embedded_feasible == r.prism_feasible &&
                    (!r.embedded_feasible || r.tolerance.accepts(r.prism_value, r.embedded_value));
    out << fmt::format("{:<48} {:<16} {:>14} {:>14} {:>10} {:>22} | {}\n", r.query, r.method, e, p, d,
                       r.tolerance.text(), value_ok ? "ok" : "DIFFERS");
    if (r.has_schedule) {
      out << fmt::format("{:<48} {:<16} {:>14} {:>14} {:>10} {:>22} | {}\n",
                         "  PRISM's adversary evaluated on our MDP", "forward pass",
                         number(r.schedule_value), number(r.prism_value),
                         signed_number(r.schedule_value - r.prism_value),
                         kAdversaryTolerance.text(), r.schedule_within ? "ok" : "DIFFERS");
    }
  }
}

// The interval MDP: the robust optima (sched = 0) and the guarantees of sigma_on, sigma_off and
// the schedules `run` wrote into OUT/schedules/, embedded against PRISM's IMDP engine.
bool robust_crosscheck(std::ostream& report, const TriangularMdp& mdp, const std::string& out_dir,
                       const PrismOptions& prism) {
  const auto imdp = interval_mdp_if_possible(mdp, kDefaultRobustBeta);
  if (!imdp) {
    report << "\nInterval MDP: not checked (the MDP carries no counts or no reward spread)\n";
    return true;
  }
  std::vector<exporters::FixedSchedule> schedules;
  std::vector<Policy> policies;
  auto add = [&](const std::string& name, const Policy& p) {
    schedules.push_back(fixed_schedule(mdp, name, p));
    policies.push_back(p);
  };
  add(sigma_on_name(mdp, 0), Policy::deterministic(mdp, sigma_on_choices(mdp, 0)));
  add("sigma_off", Policy::deterministic(mdp, sigma_off_choices(mdp)));
  for (int m = 1; m < mdp.modules(); ++m)
    add(sigma_on_name(mdp, m), Policy::deterministic(mdp, sigma_on_choices(mdp, m)));
  for (const char* name : {"matched", "tradeoff"}) {
    const fs::path file = fs::path(out_dir) / "schedules" / (std::string(name) + ".csv");
    std::error_code ec;
    if (fs::exists(file, ec)) add(name, policy_from_schedule(mdp, read_schedule_csv(file.string())));
  }
  report << fmt::format("\nInterval MDP (confidence {}, {} statements): embedded robust values vs PRISM's IMDP "
                        "engine, tolerance {:g} + {:g} |value|\n",
                        1 - imdp->beta(), imdp->statements(), kRobustAbsoluteTolerance, kRobustRelativeTolerance);
  report << fmt::format("{:<28} {:<13} {:>20} {:>20} {:>10} | ok\n", "what", "objective", "embedded", "PRISM", "diff");
  bool agree = true;
  for (int k = 0; k <= static_cast<int>(schedules.size()); ++k) {
    const PrismRobustResult r = prism_robust_values(*imdp, schedules, k, prism, out_dir);
    ObjectiveValues embedded;
    for (Objective o : all_objectives())
      embedded.set(o, k == 0 ? robust_optimum(*imdp, o).value
                             : robust_bounds(*imdp, policies[static_cast<std::size_t>(k - 1)]).get(o));
    const std::string what = k == 0 ? "robust optimum" : "guarantee of " + schedules[static_cast<std::size_t>(k - 1)].name;
    for (Objective o : all_objectives()) {
      const double e = embedded.get(o), p = r.values.get(o);
      const bool ok = std::abs(p - e) <= kRobustAbsoluteTolerance + kRobustRelativeTolerance * std::abs(e);
      agree = agree && ok;
      report << fmt::format("{:<28} {:<13} {:>20.12g} {:>20.12g} {:>10} | {}\n", what, objective_name(o), e, p,
                            signed_number(p - e), ok ? "ok" : "DIFFERS");
    }
  }
  report << fmt::format("interval MDP: {}\n", agree ? "agrees" : "DIFFERS");
  return agree;
}

int run_crosscheck(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string out_dir, objectives_text = "P_targ,P_coll,E_energy", minimize, maximize, subject_to;
  std::string only;
  int vertex_strategies = 0;
  bool no_robust = false, quiet = false;
  PrismOptions prism;
  opts.add_options()
      ("out", po::value(&out_dir)->required(), "output directory holding mdp.json")
      ("objectives", po::value(&objectives_text)->default_value(objectives_text),
       "objectives of the Pareto sets compared (2 to 4 of P_targ, P_coll, E_energy, "
       "E_energy_loc, E_duration)")
      ("minimize", po::value(&minimize), "one extra query: objective to minimize ...")
      ("maximize", po::value(&maximize), "... or to maximize")
      ("subject-to", po::value(&subject_to), "constraints of the extra query, e.g. "
       "\"P_targ>=0.99,P_coll<=0.01\"")
      ("only", po::value(&only), "run only 'prism' or only 'prism-games' (report in OUT/prism/crosscheck-prism.txt or "
                                 "crosscheck-prism-games.txt; crosscheck.txt is the whole run's)")
      ("vertex-strategies", po::value(&vertex_strategies)->default_value(0),
       "also reproduce the first N embedded vertices with PRISM's LP (one run each) and check "
       "that PRISM's strategies achieve them on our MDP")
      ("no-robust", po::bool_switch(&no_robust),
       "skip the interval-MDP check (robust optima and the schedules' guarantees against PRISM's IMDP engine)")
      ("quiet,q", po::bool_switch(&quiet), "only warnings, errors, the result line and what was written (docs/outputs.md)");
  add_prism_options(opts, prism);
  po::positional_options_description pos;
  pos.add("out", 1);
  po::variables_map vm;
  if (!parse_options("crosscheck", "OUT [options]\n\n"
                     "Runs the embedded solver and PRISM-games (Pareto vertices, -paretoepsilon 0)\n"
                     "and PRISM (constrained queries by LP and value iteration) on OUT/mdp.json\n"
                     "and prints them side by side. Exit 1 if they differ beyond the stated\n"
                     "tolerances, 3 if PRISM is missing or fails.",
                     opts, pos, args, vm)) {
    return kOk;
  }
  check_prism_options(prism);
  if (!only.empty() && only != "prism" && only != "prism-games") {
    throw InputError("command line", 0, "--only", "expected 'prism' or 'prism-games', got '" + only + "'");
  }
  if (!minimize.empty() && !maximize.empty()) {
    throw InputError("command line", 0, "--minimize", "give --minimize or --maximize, not both");
  }
  std::vector<Objective> objectives = parse_objective_list(objectives_text, "command line", "--objectives");
  std::string json = (fs::path(out_dir) / "mdp.json").string();
  std::error_code ec;
  if (!fs::exists(json, ec)) {
    throw InputError(json, 0, "", "no mdp.json in this directory (run 'tradeoff abstract' first)");
  }
  // OUT is locked while PRISM works in OUT/prism/ (no second writer can clobber its runs).
  const StagedDirectory lock(out_dir);
  TriangularMdp mdp = read_mdp_json(json, memory_cap_bytes(0));  // the default cap

  std::ostringstream report;
  report << fmt::format("crosscheck of {} ({} states, {} state-action pairs)\n\n", json,
                        mdp.state_count(), mdp.choice_count());
  bool agree = true;
  ParetoFront front = compute_pareto_front(mdp, objectives);

  if (only != "prism") {
    PrismParetoResult games = prism_games_pareto(mdp, objectives, prism, out_dir, 0.0);
    ParetoComparison cmp = compare_fronts(front, games);
    print_front_comparison(report, cmp, front, games);
    report << fmt::format("time: embedded solver {:.3f} s, PRISM-games {:.2f} s (whole run, JVM start "
                          "included): ratio {:.0f}\n\n",
                          front.stats.time_s, games.elapsed_s,
                          front.stats.time_s > 0 ? games.elapsed_s / front.stats.time_s : 0.0);
    agree = agree && cmp.agree;
  }
  if (only != "prism-games") {
    std::vector<Query> queries = default_queries(front);
    if (!minimize.empty() || !maximize.empty()) {
      Query q;
      const std::string& name = minimize.empty() ? maximize : minimize;
      auto o = objective_from_name(name);
      if (!o) {
        throw InputError("command line", 0, minimize.empty() ? "--maximize" : "--minimize",
                         "unknown objective '" + name + "'");
      }
      q.optimize = *o;
      q.maximize = minimize.empty();
      if (!subject_to.empty()) q.constraints = parse_constraints(subject_to, "command line", "--subject-to");
      queries.push_back(q);
    }
    std::vector<QueryComparison> rows;
    std::string solver;
    for (const Query& q : queries) {
      QueryResult embedded = solve_query(mdp, q);
      PrismQueryResult lp = prism_lp_schedule(mdp, q, prism, out_dir);
      PrismQueryResult vi = prism_query_value(mdp, q, prism, out_dir);
      solver = lp.solver;
      rows.push_back(compare_query(q, embedded, lp));
      rows.push_back(compare_query(q, embedded, vi));
    }
    print_query_comparisons(report, rows, solver);
    for (const auto& r : rows) agree = agree && r.agree;
    const int count = std::min<int>(vertex_strategies, static_cast<int>(front.vertices.size()));
    if (count > 0) {
      // Optimize the energy when it is an objective (the paper's question), else the first.
      const bool has_energy = std::find(objectives.begin(), objectives.end(), Objective::e_energy) !=
                              objectives.end();
      const Objective optimized = has_energy ? Objective::e_energy : objectives.front();
      report << fmt::format("\nVertices reproduced by PRISM's LP ({} with the other objectives "
                            "constrained at the vertex), tolerance {}\n",
                            objective_name(optimized), kVertexStrategyTolerance.text());
      for (int k = 0; k < count; ++k) {
        Query q = point_query(objectives, front.vertices[k].values, optimized);
        PrismQueryResult lp = prism_lp_schedule(mdp, q, prism, out_dir, fmt::format("lp-vertex-{}", k + 1));
        VertexStrategyCheck c = compare_vertex_strategy(front, k, lp, optimized);
        std::string line = fmt::format("vertex {:>3}: PRISM value {:>16}", k + 1,
                                       c.prism_feasible ? number(c.prism_value) : "infeasible");
        for (std::size_t d = 0; d < objectives.size(); ++d) {
          line += fmt::format(" | {} vertex {} strategy {}", objective_name(objectives[d]),
                              number(c.vertex_values[d]),
                              c.strategy_values.empty() ? "-" : number(c.strategy_values[d]));
        }
        report << line << " | " << (c.agree ? "ok" : "DIFFERS") << "\n";
        agree = agree && c.agree;
      }
    }
  }
  if (only != "prism-games" && !no_robust) agree = robust_crosscheck(report, mdp, out_dir, prism) && agree;
  const std::string result = fmt::format("result: {}\n", agree ? "the solvers agree within the stated tolerances"
                                                               : "the solvers DIFFER beyond the stated tolerances");
  const Console console(quiet);
  console.out() << report.str() << "\n";
  console.result() << result;
  report << "\n" << result;
  // A partial run has its own file, so that it never replaces the report of a whole one.
  const std::string report_name = only.empty() ? "crosscheck.txt" : "crosscheck-" + only + ".txt";
  fs::create_directories(fs::path(out_dir) / "prism", ec);
  write_file_atomically((fs::path(out_dir) / "prism" / report_name).string(), report.str());
  console.result() << "wrote " << (fs::path(out_dir) / "prism" / report_name).string() << "\n";
  return agree ? kOk : kCheckFailed;
}

TRADEOFF_REGISTER_COMMAND("crosscheck", "compare the embedded solver with real PRISM / PRISM-games",
                          60, run_crosscheck);

}  // namespace
}  // namespace tradeoff::cli
