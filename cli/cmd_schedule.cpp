// `tradeoff schedule OUT --vertex K | --minimize X [--subject-to C] | --maximize X ... |
// --subject-to C | --mix K:w,... | --sigma on|off | --from-adversary FILE`: turns a point of the
// front (a vertex, a convex combination of vertices, the answer of a constrained query, a reference
// schedule) or an adversary exported by PRISM into a randomized memoryless schedule, writes
// OUT/schedule.csv and prints it along the trajectory, with the nearest deterministic vertex beside
// a randomized one. An infeasible query prints the closest achievable values and exits with 1.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "abstraction/interval_mdp.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "cli/schedule_prism.h"
#include "common/atomic_file.h"
#include "common/bounded_json.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "driver/prism_cli_options.h"
#include "driver/prism_solver.h"
#include "solver/deterministic_alternative.h"
#include "solver/mixture.h"
#include "solver/objective.h"
#include "solver/off_path.h"
#include "solver/pareto_front.h"
#include "solver/pareto_json_check.h"
#include "solver/pareto_report.h"
#include "solver/prediction_error.h"
#include "solver/query.h"
#include "solver/reference_schedules.h"
#include "solver/robust_choice.h"
#include "solver/schedule.h"
#include "solver/schedule_view.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

// "energy" etc. are accepted beside the column names.
Objective objective_argument(const std::string& text, const std::string& option) {
  static const std::pair<const char*, Objective> aliases[] = {
      {"energy", Objective::e_energy}, {"energy_loc", Objective::e_energy_loc},
      {"duration", Objective::e_duration}, {"targ", Objective::p_targ}, {"coll", Objective::p_coll}};
  if (auto o = objective_from_name(text)) return *o;
  for (auto [name, o] : aliases)
    if (text == name) return o;
  throw InputError("command line", 0, option,
                   "unknown objective \"" + text + "\" (expected P_targ, P_coll, E_energy, E_energy_loc or E_duration)");
}

// The objectives `pareto` used, so that --vertex K means the same vertex as in its table.
std::vector<Objective> front_objectives(const std::string& out_dir, const std::string& objectives_text,
                                        const std::string& scenario_path, double* tolerance) {
  if (!objectives_text.empty()) return parse_objective_list(objectives_text, "command line", "--objectives");
  if (!scenario_path.empty()) return scenario_objectives(load_scenario(scenario_path));
  const fs::path pj = fs::path(out_dir) / "pareto.json";
  std::ifstream in(pj);
  if (in) {
    check_json_file_memory(pj.string(), memory_cap_bytes(0));  // the default cap
    const nlohmann::json root = parse_bounded_json<nlohmann::json>(in, pj.string());
    check_pareto_json_numbering(root, pj.string());
    if (!root.contains("objectives") || !root["objectives"].is_array())
      throw InputError(pj.string(), 0, "objectives", "expected an array of objective names");
    std::vector<std::string> names;
    for (const auto& n : root["objectives"]) {
      if (!n.is_string()) throw InputError(pj.string(), 0, "objectives", "expected objective names");
      names.push_back(n.get<std::string>());
    }
    if (root.contains("tolerance")) {
      // The front is recomputed with the tolerance it was made with; outside (0, 0.01) the hull
      // refinement would not terminate (a negative tolerance) or say nothing (a huge one).
      const nlohmann::json& t = root["tolerance"];
      if (!t.is_number() || !(t.get<double>() > 0.0 && t.get<double>() < 1e-2))
        throw InputError(pj.string(), 0, "tolerance", "expected a number in (0, 0.01), got " + t.dump());
      *tolerance = t.get<double>();
    }
    return parse_objectives(names, pj.string(), "objectives");
  }
  return {Objective::p_targ, Objective::p_coll, Objective::e_energy};
}

std::string values_text(const ObjectiveValues& v) {
  std::string out;
  for (Objective o : all_objectives()) out += fmt::format("  {:<13} {}\n", objective_name(o), plain_decimal(v.get(o)));
  return out;
}

// The schedule's predicted values with their standard errors and 95% intervals.
std::string prediction_text(const Prediction& p) {
  std::string out;
  for (Objective o : all_objectives()) {
    const double se = p.se.get(o);
    const PredictionInterval iv = p.interval(o);
    out += std::isfinite(se) ? fmt::format("  {:<13} {}  +- {}  (95%: {} .. {})\n", objective_name(o),
                                           plain_decimal(p.value.get(o)), plain_decimal(se, 3),
                                           plain_decimal(iv.low, 6), plain_decimal(iv.high, 6))
                             : fmt::format("  {:<13} {}  (no error bar: the MDP carries no sampling data)\n",
                                           objective_name(o), plain_decimal(p.value.get(o)));
  }
  return out;
}

// "1:0.3,4:0.7" -> vertex indices (1-based) and weights.
std::vector<std::pair<int, double>> parse_mix(const std::string& text) {
  std::vector<std::pair<int, double>> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("");
      out.emplace_back(std::stoi(item.substr(0, colon)), std::stod(item.substr(colon + 1)));
    } catch (const std::exception&) {
      throw InputError("command line", 0, "--mix", "expected K:WEIGHT,K:WEIGHT,..., got \"" + item + "\"");
    }
  }
  if (out.empty()) throw InputError("command line", 0, "--mix", "no vertex given");
  return out;
}

// Rounded up to two significant digits: an estimate should not look more precise than it is.
std::uint64_t round_up_two_digits(double v) {
  if (!(v > 1.0)) return 1;
  double step = 1.0;
  while (v / step >= 100.0) step *= 10.0;
  return static_cast<std::uint64_t>(std::ceil(v / step) * step);
}

// Why --robust found nothing and how many particles might change that (docs/uncertainty.md).
std::string robust_miss_text(const RobustChoice& rc, std::uint64_t particles) {
  if (rc.nearest_misses.empty()) return "";
  std::string out = fmt::format("nearest to passing: {}\n", rc.nearest_description);
  const ConstraintMiss* binding = nullptr;
  double need = 0.0;
  for (const ConstraintMiss& m : rc.nearest_misses) {
    out += fmt::format("  {}: guaranteed {}, estimate {}: {}\n", constraint_text(m.constraint),
                       plain_decimal(m.guarantee, 6), plain_decimal(m.estimate, 6),
                       m.miss > 0.0 ? "misses by " + plain_decimal(m.miss, 6) : std::string("met"));
    const double n = particles_to_meet(static_cast<double>(particles), m.estimate, m.guarantee, m.constraint);
    if (!binding || n > need) {
      binding = &m;
      need = n;
    }
  }
  if (!std::isfinite(rc.particles_needed)) {
    out += fmt::format("its estimate misses {} itself: more particles move the guarantees towards the estimates,\n"
                       "  not past them, so no particle count makes it pass; relax the constraints instead\n",
                       constraint_text(binding->constraint));
    return out;
  }
  const double width = std::abs(binding->guarantee - binding->estimate);
  const double margin = std::abs(binding->estimate - binding->constraint.bound);
  out += fmt::format("estimated particles for it to pass: about {} (this MDP has {})\n  a guarantee's distance from "
                     "its estimate shrinks like 1/sqrt(N): N x (distance / margin)^2 = {} x ({} / {})^2 at {};\n"
                     "  an estimate only, since the estimates move with the particles too (docs/uncertainty.md)\n",
                     round_up_two_digits(rc.particles_needed), particles, particles, plain_decimal(width, 6),
                     plain_decimal(margin, 6), constraint_text(binding->constraint));
  return out;
}

int randomized_states(const Schedule& s) {
  int n = 0;
  for (int i = 0; i <= s.waypoints(); ++i)
    for (int j = 0; j <= i; ++j) n += s.is_deterministic(i, j) ? 0 : 1;
  return n;
}

// The nearest deterministic schedule beside a randomized query answer (docs/solver.md).
std::string deterministic_alternative_text(const ParetoFront& front, const Query& q, const ObjectiveValues& chosen,
                                           const std::string& out_dir) {
  const auto alt = nearest_deterministic_vertex(front, q);
  if (!alt) return "";
  const ObjectiveValues& v = front.vertices[alt->vertex - 1].values;
  std::vector<Objective> shown;
  if (q.optimize) shown.push_back(*q.optimize);
  for (const Constraint& c : q.constraints)
    if (std::find(shown.begin(), shown.end(), c.objective) == shown.end()) shown.push_back(c.objective);
  std::string values;
  for (Objective o : shown)
    values += fmt::format("{}{} {} against {}", values.empty() ? "" : ", ", objective_name(o),
                          plain_decimal(v.get(o), 6), plain_decimal(chosen.get(o), 6));
  std::string out;
  if (alt->meets_constraints)
    out = fmt::format("nearest deterministic schedule: Pareto vertex {}, {} that meets every constraint\n",
                      alt->vertex,
                      q.optimize ? fmt::format("the vertex with the {} {}", q.maximize ? "highest" : "lowest",
                                               objective_name(*q.optimize))
                                 : std::string("the first vertex"));
  else
    out = fmt::format("nearest deterministic schedule: none of the {} Pareto vertices meets every constraint (only a "
                      "randomized schedule does);\n  the nearest is vertex {}, short by {} of a constrained "
                      "objective's range over the vertices\n",
                      front.vertices.size(), alt->vertex, plain_decimal(alt->shortfall, 4));
  return out + fmt::format("  vertex {} against this schedule: {}\n  write it with: tradeoff schedule {} --vertex {}\n",
                           alt->vertex, values, out_dir, alt->vertex);
}

int run_schedule(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string out_dir, output, minimize, maximize, subject_to, objectives_text, scenario_path, mix, sigma;
  std::string adversary_path, adversary_states;
  bool repair = false;
  int vertex = 0;
  unsigned threads = 0;
  std::string solver = "embedded";
  bool held_out = false, robust = false, quiet = false;
  double beta = kDefaultRobustBeta;
  PrismOptions prism;
  opts.add_options()
      ("out", po::value(&out_dir)->required(), "output directory OUT holding mdp.json")
      ("solver", po::value(&solver)->default_value("embedded"),
       "for --minimize/--maximize/--subject-to: embedded (default) or prism (PRISM's LP and its "
       "exported strategy; docs/prism-driver.md)")
      ("vertex", po::value(&vertex), "Pareto vertex K (numbered as in `tradeoff pareto`'s table; refused when "
                                     "OUT/pareto.json is PRISM-games', whose vertices have no schedules)")
      ("mix", po::value(&mix), "convex combination of vertices, e.g. 1:0.25,3:0.75")
      ("minimize", po::value(&minimize), "objective to minimize (e.g. E_energy)")
      ("maximize", po::value(&maximize), "objective to maximize (e.g. P_targ)")
      ("subject-to", po::value(&subject_to), "constraints, e.g. \"P_targ>=0.99,P_coll<=0.01\"; alone: "
                                             "is this achievable?")
      ("sigma", po::value(&sigma), "a reference schedule: on (sigma_on) or off (sigma_off); with several "
                                   "localization modules on:NAME (sigma_on:NAME; on is the first module's)")
      ("from-adversary", po::value(&adversary_path),
       "a strategy PRISM exported with -lp -exportadv FILE (e.g. model.props property 5), checked against mdp.json")
      ("adversary-states", po::value(&adversary_states),
       "with --from-adversary: PRISM's -exportstates file of the same run, which maps its state indices to s "
       "(needed when PRISM did not reach every state of model.prism)")
      ("repair", po::bool_switch(&repair),
       "with --solver prism: if PRISM's strategy misses a constraint on our MDP (its file has 6 digits), "
       "write the embedded exact LP's schedule instead (default: keep PRISM's and warn)")
      ("objectives", po::value(&objectives_text), "objectives of the front (default: those of OUT/pareto.json)")
      ("scenario", po::value(&scenario_path), "scenario YAML whose `objectives` set the front's")
      ("output,o", po::value(&output), "schedule file (default OUT/schedule.csv)")
      ("robust", po::bool_switch(&robust),
       "with --minimize/--maximize/--subject-to: choose by the robust guarantees (with confidence 1 - beta) "
       "instead of the estimates; among the vertices, their pairwise mixtures and the robust optima (when none "
       "qualifies: by how much the nearest misses, and an estimate of the particles it would need)")
      ("beta", po::value(&beta)->default_value(kDefaultRobustBeta, "0.05"), "the guarantees' confidence is 1 - beta")
      ("held-out", po::bool_switch(&held_out),
       "also evaluate the schedule on OUT/mdp-held-out.json, an independently seeded MDP it was not chosen on")
      ("threads,j", po::value(&threads)->default_value(0), "worker threads (0 = every core; at most 1024)")
      ("quiet,q", po::bool_switch(&quiet),
       "only warnings, errors, why no schedule was written and what was (docs/outputs.md)");
  add_prism_options(opts, prism);
  po::positional_options_description pos;
  pos.add("out", 1);
  po::variables_map vm;
  if (!parse_options("schedule", "OUT (--vertex K | --mix K:w,... | --minimize X | --maximize X | "
                                 "--subject-to C | --sigma on|off|on:NAME | --from-adversary FILE) [options]",
                     opts, pos, args, vm))
    return kOk;
  const Console console(quiet);
  const int modes = (vm.count("vertex") > 0) + (vm.count("mix") > 0) + (vm.count("minimize") > 0) +
                    (vm.count("maximize") > 0) + (vm.count("sigma") > 0) + (vm.count("from-adversary") > 0) +
                    (vm.count("subject-to") > 0 && !vm.count("minimize") && !vm.count("maximize"));
  if (modes != 1)
    throw InputError("command line", 0, "schedule",
                     "give exactly one of --vertex, --mix, --minimize, --maximize, --subject-to, --sigma, "
                     "--from-adversary");
  if (output.empty()) output = (fs::path(out_dir) / "schedule.csv").string();
  if (const fs::path ext = fs::path(output).extension(); ext == ".prism" || ext == ".props")
    throw InputError("command line", 0, "--output",
                     "the schedule file may not end in " + ext.string() +
                         ": the schedule-fixed PRISM model is written beside it, as FILE.prism and FILE.props");
  if (solver != "embedded" && solver != "prism")
    throw InputError("command line", 0, "--solver", "expected embedded or prism, got \"" + solver + "\"");
  if (solver == "prism" && (vm.count("vertex") || vm.count("mix") || vm.count("sigma") || vm.count("from-adversary")))
    throw InputError("command line", 0, "--solver",
                     "--solver prism answers --minimize, --maximize or --subject-to queries only");
  check_prism_options(prism);
  if (repair && solver != "prism") throw InputError("command line", 0, "--repair", "goes with --solver prism");
  if (vm.count("adversary-states") && !vm.count("from-adversary"))
    throw InputError("command line", 0, "--adversary-states", "goes with --from-adversary");
  if (robust && (vm.count("vertex") || vm.count("mix") || vm.count("sigma") || vm.count("from-adversary")))
    throw InputError("command line", 0, "--robust", "goes with --minimize, --maximize or --subject-to");
  if (robust && solver != "embedded") throw InputError("command line", 0, "--robust", "needs the embedded solver");
  if (!(beta > 0.0 && beta < 1.0)) throw InputError("command line", 0, "--beta", "expected 0 < beta < 1");
  std::string solver_comment;  // "# solver: ..." first line of schedule.csv when not embedded

  const fs::path json = fs::path(out_dir) / "mdp.json";
  std::error_code ec;
  if (!fs::exists(json, ec))
    throw InputError(json.string(), 0, "", "not found (run `tradeoff abstract` or `tradeoff pareto` first)");
  // OUT is locked while its mdp.json and pareto.json are read and PRISM works in OUT/prism/, so
  // no other writer replaces them meanwhile (a second one is refused, exit 6); the default
  // OUT/schedule.csv is staged and moved in, another -o file written atomically.
  const bool staged_output = fs::path(output) == fs::path(out_dir) / "schedule.csv";
  if (!staged_output) {
    OutputGuard guard;
    guard.reads(json.string(), "the MDP this command reads");
    guard.reads((fs::path(out_dir) / "pareto.json").string(), "the Pareto front this command reads");
    guard.reads(scenario_path, "the scenario this command reads (--scenario)");
    if (held_out) guard.reads((fs::path(out_dir) / kHeldOutMdpFile).string(), "the held-out MDP this command reads");
    guard.check_file(output, "-o", "the schedule");
  }
  StagedDirectory staged(out_dir);
  const std::string written = staged_output ? (fs::path(staged.path()) / "schedule.csv").string() : output;
  const TriangularMdp mdp = read_mdp_json(json.string(), memory_cap_bytes(0));  // the default cap
  if (!mdp.is_triangular())
    throw InputError(json.string(), 0, "waypoints", "schedules need a triangular MDP");
  std::optional<TriangularMdp> held;
  if (held_out) held = read_held_out_mdp(out_dir, mdp, memory_cap_bytes(0));

  Policy policy;
  std::string what;
  // What is said beside a randomized schedule: the query it answers (the nearest vertex is
  // looked up then), or a text known already (--mix, --robust).
  std::optional<Query> answered;
  std::string alternative;
  if (vm.count("vertex") || vm.count("mix")) {
    require_front_with_schedules(out_dir, vm.count("vertex") ? "--vertex" : "--mix");
    ParetoOptions options;
    const auto objectives = front_objectives(out_dir, objectives_text, scenario_path, &options.tolerance);
    options.threads = resolve_threads(threads);
    const ParetoFront front = compute_pareto_front(mdp, objectives, options);
    const int count = static_cast<int>(front.vertices.size());
    auto check_index = [&](int k, const char* option) {
      if (k < 1 || k > count)
        throw InputError("command line", 0, option,
                         fmt::format("vertex {} does not exist; the front has vertices 1..{}", k, count));
    };
    if (vm.count("vertex")) {
      check_index(vertex, "--vertex");
      policy = Policy::deterministic(mdp, front.vertices[vertex - 1].choice);
      what = fmt::format("Pareto vertex {} of {}", vertex, count);
    } else {
      std::vector<std::vector<std::uint8_t>> choices;
      std::vector<double> weights;
      for (auto [k, w] : parse_mix(mix)) {
        check_index(k, "--mix");
        if (!(w >= 0.0)) throw InputError("command line", 0, "--mix", "weights must be non-negative");
        choices.push_back(front.vertices[k - 1].choice);
        weights.push_back(w);
      }
      double total = 0.0;
      for (double w : weights) total += w;
      if (std::abs(total - 1.0) > 1e-9)
        throw InputError("command line", 0, "--mix", fmt::format("weights sum to {}, not 1", total));
      policy = mixture_policy(mdp, choices, weights);
      what = "convex combination " + mix;
      std::string vertices;
      for (auto [k, w] : parse_mix(mix))
        if (w > 0.0) vertices += fmt::format("{}{}", vertices.empty() ? "" : ", ", k);
      alternative = "deterministic schedules it mixes: vertices " + vertices + "\n  write one with: tradeoff schedule " +
                    out_dir + " --vertex K\n";
    }
  } else if (vm.count("from-adversary")) {
    ScheduleFromPrism from = schedule_from_adversary(mdp, adversary_path, adversary_states, console);
    policy = std::move(from.policy);
    what = std::move(from.what);
    solver_comment = std::move(from.comment);
  } else if (vm.count("sigma")) {
    int module = 0;
    bool known = sigma == "on" || sigma == "off";
    std::string modules_text;
    for (int m = 0; m < mdp.modules() && mdp.modules() >= 2; ++m) {
      const std::string& name = mdp.module_names()[static_cast<std::size_t>(m)];
      modules_text += (modules_text.empty() ? "" : ", ") + ("on:" + name);
      if (sigma == "on:" + name) {
        known = true;
        module = m;
      }
    }
    if (!known)
      throw InputError("command line", 0, "--sigma",
                       "expected on or off" + (modules_text.empty() ? std::string() : ", or one of " + modules_text) +
                           ", got \"" + sigma + "\"");
    policy = Policy::deterministic(mdp, sigma == "off" ? sigma_off_choices(mdp) : sigma_on_choices(mdp, module));
    what = sigma == "off" ? std::string("sigma_off") : sigma_on_name(mdp, module);
  } else {
    Query q;
    if (!minimize.empty()) q.optimize = objective_argument(minimize, "--minimize");
    if (!maximize.empty()) {
      q.optimize = objective_argument(maximize, "--maximize");
      q.maximize = true;
    }
    if (!subject_to.empty()) q.constraints = parse_constraints(subject_to, "command line", "--subject-to");
    if (robust) {
      const auto imdp = interval_mdp_if_possible(mdp, beta);
      if (!imdp)
        throw InputError(json.string(), 0, "spread",
                         "--robust needs the counts and the rewards' spread of mdp.json version 2 (abstract again)");
      ParetoOptions options;
      const auto objectives = front_objectives(out_dir, objectives_text, scenario_path, &options.tolerance);
      options.threads = resolve_threads(threads);
      const RobustChoice rc = robust_choice(mdp, *imdp, compute_pareto_front(mdp, objectives, options), q);
      std::string asked = q.optimize ? fmt::format("{} {}", q.maximize ? "maximum" : "minimum", objective_name(*q.optimize))
                                     : std::string("achievability");
      if (!q.constraints.empty()) {
        asked += " subject to";
        for (const Constraint& c : q.constraints) asked += " " + constraint_text(c);
      }
      const std::string conf = fmt::format("{:g}%", 100 * (1 - beta));
      if (!rc.feasible) {
        console.result() << fmt::format("robust {}: no candidate meets the constraints with {} confidence ({} candidates: "
                                 "vertices, their pairwise mixtures, the robust optima)\n",
                                 asked, conf, rc.candidates)
                  << "best guarantees reachable, each on its own:\n"
                  << fmt::format("  P_targ >= {}\n  P_coll <= {}\n  E_energy <= {}\n  E_duration <= {}\n",
                                 plain_decimal(rc.best_reachable.p_targ, 6), plain_decimal(rc.best_reachable.p_coll, 6),
                                 plain_decimal(rc.best_reachable.energy_j, 6),
                                 plain_decimal(rc.best_reachable.duration_s, 6))
                  << robust_miss_text(rc, mdp.particles()) << "no schedule written\n";
        return kCheckFailed;
      }
      if (rc.best_vertex > 0 && rc.description != fmt::format("vertex {}", rc.best_vertex))
        alternative = fmt::format("nearest deterministic schedule: vertex {}, the best vertex whose guarantees meet "
                                  "every constraint\n  with {} confidence: P_targ >= {}, P_coll <= {}, E_energy <= {} J, "
                                  "E_duration <= {} s\n  write it with: tradeoff schedule {} --vertex {}\n",
                                  rc.best_vertex, conf, plain_decimal(rc.best_vertex_bound.p_targ, 6),
                                  plain_decimal(rc.best_vertex_bound.p_coll, 6),
                                  plain_decimal(rc.best_vertex_bound.energy_j, 6),
                                  plain_decimal(rc.best_vertex_bound.duration_s, 6), out_dir, rc.best_vertex);
      else if (rc.best_vertex == 0)
        alternative = "nearest deterministic schedule: no vertex's guarantees meet every constraint\n";
      console.out() << fmt::format("robust {}: {} of {} candidates\n", asked, rc.description, rc.candidates)
                << fmt::format("with {} confidence: P_targ >= {}, P_coll <= {}, E_energy <= {} J, E_duration <= {} s\n",
                               conf, plain_decimal(rc.bound.p_targ, 6), plain_decimal(rc.bound.p_coll, 6),
                               plain_decimal(rc.bound.energy_j, 6), plain_decimal(rc.bound.duration_s, 6));
      policy = rc.policy;
      what = "robust " + asked + ": " + rc.description;
    } else if (solver == "prism") {
      ScheduleFromPrism from = schedule_by_prism_lp(mdp, q, prism, out_dir, repair, console);
      if (!from.written) return kCheckFailed;
      policy = std::move(from.policy);
      answered = q;
      what = std::move(from.what);
      solver_comment = std::move(from.comment);
    } else {
    {
      // Infeasible: the closest point is settled so that no schedule dominates it on the front's
      // objectives either (solver/query.h).
      double tolerance = 0.0;
      q.closest_not_dominated_in = front_objectives(out_dir, objectives_text, scenario_path, &tolerance);
    }
    const QueryResult r = solve_query(mdp, q);
    what = q.optimize ? fmt::format("{} {}", q.maximize ? "maximum" : "minimum", objective_name(*q.optimize))
                      : std::string("achievability");
    if (!q.constraints.empty()) {
      what += " subject to";
      for (const Constraint& c : q.constraints) what += " " + constraint_text(c);
    }
    (r.status == QueryStatus::infeasible ? console.result() : console.out()) << what << ": " << r.message << "\n";
    if (r.status == QueryStatus::infeasible) {
      std::string best;
      if (q.optimize) best = fmt::format("; the {} {} there", q.maximize ? "highest" : "lowest", objective_name(*q.optimize));
      console.result() << fmt::format("closest achievable (every constraint relaxed by {} of its range{}, and no schedule "
                               "dominates it):\n",
                               plain_decimal(r.relaxation, 6), best)
                << values_text(r.closest_values) << "no schedule written\n";
      return kCheckFailed;
    }
    policy = r.policy;
    answered = q;
    if (q.optimize)
      console.out() << fmt::format("LP optimum {}, schedule evaluates to {}\n", plain_decimal(r.lp_value),
                               plain_decimal(r.values.get(*q.optimize)));
    }  // embedded solver
  }

  // One rule for the rows the schedule never reaches (docs/solver.md); sigma_on and sigma_off are
  // written as defined at every state.
  if (!vm.count("sigma")) policy = with_canonical_off_path(mdp, policy);
  const Schedule schedule = schedule_from_policy(mdp, policy);
  console.out() << "schedule: " << what << "\n" << prediction_text(predict(mdp, schedule)) << "\n";
  if (held)
    console.out() << fmt::format("on the held-out MDP (seed {}):\n", held->provenance().seed)
              << prediction_text(predict(*held, schedule)) << "\n";
  console.out() << schedule_trajectory_view(mdp, schedule);
  if (randomized_states(schedule) > 0) {
    if (answered) {
      ParetoOptions options;
      const auto objectives = front_objectives(out_dir, objectives_text, scenario_path, &options.tolerance);
      options.threads = resolve_threads(threads);
      alternative = deterministic_alternative_text(compute_pareto_front(mdp, objectives, options), *answered,
                                                   evaluate_schedule(mdp, schedule), out_dir);
    }
    console.out() << alternative;
  }
  if (solver_comment.empty()) {
    write_schedule_csv(schedule, written);
  } else {
    std::ostringstream csv;
    write_schedule_csv(schedule, csv);
    write_file_atomically(written, solver_comment + csv.str());
  }
  // The schedule fixed in a DTMC beside it (schedule.prism, .props), for P=? [ F "targ" ] in PRISM.
  const auto model_files = write_schedule_model_beside(mdp, schedule, what, written);
  staged.commit();
  console.result() << "wrote " << output << "\n";
  for (const std::string& f : model_files)
    console.result() << "wrote " << (fs::path(output).parent_path() / fs::path(f).filename()).string() << "\n";
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("schedule", "schedule for a Pareto vertex or a constrained query (OUT/schedule.csv)",
                          40, run_schedule);

}  // namespace
}  // namespace tradeoff::cli
