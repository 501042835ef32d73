#include "cli/pipeline.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <ostream>
#include <yaml-cpp/yaml.h>

#include "abstraction/mdp_json.h"
#include "abstraction/window_gap.h"
#include "common/atomic_file.h"
#include "common/file_bytes.h"
#include "common/one_line_text.h"
#include "common/input_error.h"
#include "common/progress.h"
#include "abstraction/geometry.h"
#include "exporters/export_all.h"
#include "solver/certain_collision.h"
#include "solver/reference_schedules.h"

namespace tradeoff::cli {

void add_abstraction_options(po::options_description& opts, AbstractionOptions& ab) {
  opts.add_options()
      ("particles,N", po::value(&ab.particles), "particles per belief, at least 1 (default: the scenario's)")
      ("seed", po::value(&ab.seed), "random seed (default: the scenario's)")
      ("threads,j", po::value(&ab.threads)->default_value(0), "worker threads (0 = every core; at most 1024)")
      ("max-memory", po::value(&ab.max_memory_mb)->default_value(0),
       "refuse to allocate more than this many MiB (0 = half of physical memory)")
      ("window", po::value(&ab.window),
       "bound the abstraction: full, auto, or K (build s_i^j only for i - j <= K); default: the scenario's "
       "abstraction.window (docs/semantics.md, Bounded window)")
      ("window-epsilon", po::value(&ab.window_epsilon),
       "with --window auto: stop a diagonal once its off-belief keeps less than this fraction (default 1e-3)")
      ("force", po::bool_switch(&ab.force), "reuse an output directory made from another scenario")
      ("quiet,q", po::bool_switch(&ab.quiet), "only warnings, errors, the verdict and what was written (docs/outputs.md)");
}

void write_scenario_stamp(const std::string& dir, const Scenario& sc) {
  write_file_atomically((std::filesystem::path(dir) / "scenario.hash").string(), sc.source_hash + "\n");
}

namespace {

// The `name:` of the scenario copy an earlier command left in OUT (scenario.yaml), or "" if there
// is none or it cannot be read.
std::string previous_scenario_name(const std::string& out_dir) {
  try {
    const YAML::Node root = YAML::LoadFile((std::filesystem::path(out_dir) / "scenario.yaml").string());
    if (root.IsMap() && root["name"] && root["name"].IsScalar()) return root["name"].as<std::string>();
  } catch (const std::exception&) {
  }
  return "";
}

}  // namespace

void check_output_reuse(const std::string& out_dir, const Scenario& sc, bool force) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(out_dir) / "scenario.hash");
  std::string previous;
  if (!in || !std::getline(in, previous) || previous.empty() || previous == sc.source_hash || force) return;
  // The same scenario edited (its name kept) replaces its earlier results, so that a Makefile
  // that depends on the scenario file can run the abstraction again.
  const std::string name = previous_scenario_name(out_dir);
  if (!name.empty() && name == sc.name) return;
  throw InputError(out_dir, 0, "-o",
                   "this output directory holds results of another scenario (" +
                       (name.empty() ? std::string() : "'" + one_line_text(name) + "', ") + "hash " + previous +
                       "); expected a fresh directory, the same scenario (edited, its name kept), or --force to "
                       "replace them");
}

void write_scenario_copy(const std::string& dir, const std::string& scenario_path) {
  write_file_atomically((std::filesystem::path(dir) / "scenario.yaml").string(), read_file_bytes(scenario_path));
}

const std::vector<std::string>& mdp_derived_outputs() {
  // docs/outputs.md lists them; a command that adds an output of the MDP to OUT adds its name here.
  static const std::vector<std::string> names = {
      "mdp.json", "mdp-held-out.json", "model.prism", "model.props", "model-games.prism", "model-games.props",
      "model.tra", "model.sta", "model.lab", "model-energy.trew", "model-energy_loc.trew", "model-duration.trew",
      "model.dot", "model-robust.prism", "model-robust.props", "model-sched.prism", "model-sched.props",
      "pareto.csv", "pareto.json", "design_points.csv", "schedule.csv", "schedule.prism", "schedule.props",
      "schedules", "validation.json", "validation.csv", "trajectories", "simulate", "report.md", "figures",
      "crosscheck.txt", "prism", "fidelity"};
  return names;
}

std::size_t memory_cap_bytes(double max_memory_mb) {
  return max_memory_mb > 0 ? static_cast<std::size_t>(max_memory_mb * 1024.0 * 1024.0) : default_memory_cap_bytes();
}

std::size_t AbstractionOptions::max_memory_bytes() const { return memory_cap_bytes(max_memory_mb); }

namespace {
BuildOptions build_options(const AbstractionOptions& ab) {
  BuildOptions opt;
  opt.particles = ab.particles;
  opt.seed = ab.seed;
  opt.seed_set = ab.seed_set;
  opt.threads = resolve_threads(ab.threads);
  opt.show_progress = !ab.quiet;
  opt.max_memory_bytes = static_cast<std::size_t>(ab.max_memory_mb * 1024.0 * 1024.0);
  if (!ab.window.empty()) opt.window = parse_window(ab.window);
  if (!ab.window_epsilon.empty()) {
    std::size_t used = 0;
    double e = 0.0;
    try {
      e = std::stod(ab.window_epsilon, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != ab.window_epsilon.size() || !(e > 0 && e < 1))
      throw InputError("command line", 0, "--window-epsilon",
                       "expected a number in (0, 1); got '" + ab.window_epsilon + "'");
    opt.window_epsilon = e;
  }
  return opt;
}
}  // namespace

void check_abstraction_memory(const Scenario& sc, const AbstractionOptions& ab) {
  check_build_memory(sc, build_options(ab));
}

TriangularMdp abstract_scenario(const Scenario& sc, const AbstractionOptions& ab, BuildStats* stats) {
  return build_mdp(sc, build_options(ab), stats);
}

void add_held_out_options(po::options_description& opts, HeldOutOptions& held) {
  opts.add_options()
      ("held-out", po::bool_switch(&held.enabled),
       "also abstract a second, independently seeded MDP (OUT/mdp-held-out.json) and evaluate the schedules on it")
      ("held-out-seed", po::value(&held.seed), "the held-out MDP's seed (default: the seed + 1)");
}

std::uint64_t held_out_seed(const HeldOutOptions& held, std::uint64_t main_seed) {
  const std::uint64_t s = held.seed_set ? held.seed : main_seed + 1;
  if (s == main_seed)
    throw InputError("command line", 0, "--held-out-seed",
                     "expected a seed other than the abstraction's own (" + std::to_string(main_seed) + ")");
  return s;
}

TriangularMdp abstract_held_out(const Scenario& sc, AbstractionOptions ab, std::uint64_t seed) {
  ab.seed = seed;
  ab.seed_set = true;
  return abstract_scenario(sc, ab, nullptr);
}

TriangularMdp read_held_out_mdp(const std::string& out_dir, const TriangularMdp& main, std::size_t max_memory_bytes) {
  const std::string path = (std::filesystem::path(out_dir) / kHeldOutMdpFile).string();
  if (!std::filesystem::exists(path))
    throw InputError(path, 0, "--held-out",
                     "not found: make it with `tradeoff run --held-out` or `tradeoff abstract --held-out`");
  TriangularMdp held = read_mdp_json(path, max_memory_bytes);
  const MdpProvenance &a = main.provenance(), &b = held.provenance();
  if (held.waypoints() != main.waypoints() || held.particles() != main.particles() ||
      b.scenario_hash != a.scenario_hash)
    throw InputError(path, 0, "", fmt::format("is not a held-out MDP of OUT/mdp.json: expected scenario hash {}, {} "
                                              "particles, {} waypoints; found {}, {}, {}",
                                              a.scenario_hash, main.particles(), main.waypoints(), b.scenario_hash,
                                              held.particles(), held.waypoints()));
  if (b.seed == a.seed)
    throw InputError(path, 0, "provenance.seed",
                     fmt::format("the held-out MDP has OUT/mdp.json's own seed {}: it is not independent", a.seed));
  return held;
}

void write_all_exports(const TriangularMdp& mdp, const Scenario& sc, const std::string& out_dir, const Console& console,
                       bool robust) {
  exporters::ExportOptions options;
  options.properties.duration_objective = exporters::scenario_has_duration_objective(sc);
  exporters::ExportFormats formats = exporters::ExportFormats::all();
  formats.robust = robust;
  options.schedules = reference_fixed_schedules(mdp);
  const auto result = exporters::export_all(mdp, out_dir, formats, options);
  for (const std::string& note : result.notes) console.note(note);
}

exporters::FixedSchedule fixed_schedule(const TriangularMdp& mdp, const std::string& name, const Policy& policy) {
  exporters::FixedSchedule f{name, {}};
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    f.probability.emplace_back();
    for (std::size_t c = 0; c < mdp.state(s).choices.size(); ++c) f.probability.back().push_back(policy.probability(s, c));
  }
  return f;
}

std::vector<exporters::FixedSchedule> reference_fixed_schedules(const TriangularMdp& mdp) {
  if (!mdp.is_triangular()) return {};
  std::vector<exporters::FixedSchedule> out = {
      fixed_schedule(mdp, sigma_on_name(mdp, 0), Policy::deterministic(mdp, sigma_on_choices(mdp, 0))),
      fixed_schedule(mdp, "sigma_off", Policy::deterministic(mdp, sigma_off_choices(mdp)))};
  for (int m = 1; m < mdp.modules(); ++m)  // the other modules' sigma_on after sigma_off, which stays sched = 2
    out.push_back(fixed_schedule(mdp, sigma_on_name(mdp, m), Policy::deterministic(mdp, sigma_on_choices(mdp, m))));
  return out;
}

std::vector<std::string> write_run_schedule_model(const TriangularMdp& mdp,
                                                  std::vector<exporters::FixedSchedule> validated,
                                                  const ParetoFront& front, const std::string& out_dir) {
  for (std::size_t k = 0; k < front.vertices.size(); ++k)
    validated.push_back(fixed_schedule(mdp, fmt::format("Pareto vertex {}", k + 1),
                                       Policy::deterministic(mdp, front.vertices[k].choice)));
  return exporters::write_schedule_files(mdp, validated, out_dir);
}

std::vector<std::string> write_schedule_model_beside(const TriangularMdp& mdp, const Schedule& schedule,
                                                     const std::string& name, const std::string& schedule_path) {
  namespace fs = std::filesystem;
  const fs::path stem = fs::path(schedule_path).replace_extension();
  const std::vector<exporters::FixedSchedule> one = {fixed_schedule(mdp, name, policy_from_schedule(mdp, schedule))};
  const fs::path dir = stem.has_parent_path() ? stem.parent_path() : fs::path(".");
  return exporters::write_schedule_files(mdp, one, dir.string(), stem.filename().string(), /*selectable=*/false);
}

void print_abstraction_summary(std::ostream& out, const Scenario& sc, const TriangularMdp& mdp,
                               const BuildStats& stats) {
  out << fmt::format("scenario      {} ({}, hash {})\n", sc.name, robot_model_name(sc.model), sc.source_hash);
  out << fmt::format("waypoints     {}\n", mdp.waypoints());
  out << fmt::format("states        {}\n", mdp.state_count());
  out << fmt::format("state-actions {}\n", mdp.choice_count());
  out << fmt::format("particles     {} per belief (seed {})\n", mdp.particles(), mdp.provenance().seed);
  if (is_bounded(mdp)) {
    const MdpProvenance& p = mdp.provenance();
    out << fmt::format("window        {}: {} of {} decision states built, {} pruned choices, gap at most {:.3g}\n",
                       window_label(p.window, p.window_epsilon),
                       built_state_count(mdp) - 3, mdp.state_count() - 3, pruned_choice_count(mdp),
                       worst_case_pruned_mass(mdp));
  }
  out << fmt::format("build time    {:.2f} s\n", stats.build_time_s);
  out << fmt::format("speed         {:.1f} million particle-steps/s ({} steps)\n",
                     stats.particle_steps_per_s() / 1e6, stats.particle_steps);
  if (mdp.provenance().timeouts > 0)
    out << fmt::format("timeouts      {} on-law particles hit controller.timeout_s (see the warning)\n",
                       mdp.provenance().timeouts);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

namespace {

// The first obstacle the straight segment between x~_i and x~_{i+1} meets, or "" (x~_0 is the
// initial position). Only a hint: the robot follows its control law, not the straight line.
std::string obstacle_between(const Scenario& sc, int i) {
  const Point2 a = i == 0 ? Point2{sc.initial_state[0], sc.initial_state[1]} : sc.waypoints[static_cast<std::size_t>(i - 1)];
  const Point2 b = sc.waypoints[static_cast<std::size_t>(i)];
  for (std::size_t k = 0; k < sc.workspace.obstacles.size(); ++k)
    if (segment_meets_polygon(sc.workspace.obstacles[k], a, b)) return sc.workspace.obstacle_names[k];
  return "";
}

}  // namespace

void Findings::print(const Console& console) const {
  for (const std::string& w : warnings) console.warning(w);
  for (const std::string& n : notes) console.note(n);
}

void Findings::add(const Findings& other) {
  warnings.insert(warnings.end(), other.warnings.begin(), other.warnings.end());
  notes.insert(notes.end(), other.notes.begin(), other.notes.end());
}

namespace {
// Timeouts in at least this share of the on-law runs make a warning, fewer a note: a handful in
// 10^5 moves no estimate beyond its standard error.
constexpr double kTimeoutWarningShare = 1e-3;
}  // namespace

Findings abstraction_findings(const Scenario& sc, const AbstractionOptions& ab, const TriangularMdp& mdp) {
  Findings found;
  if (const std::uint64_t t = mdp.provenance().timeouts; t > 0) {
    // Each on and sbo choice runs all N particles through an on-law until its trigger.
    std::uint64_t on_runs = 0;
    for (const MdpState& st : mdp.states())
      for (const Choice& c : st.choices)
        if (st.reached > 0 && (c.action == Action::on || c.action == Action::sbo)) on_runs += mdp.particles();
    const double share = on_runs > 0 ? static_cast<double>(t) / static_cast<double>(on_runs) : 1.0;
    (share >= kTimeoutWarningShare ? found.warnings : found.notes).push_back(fmt::format(
        "{} of the {} particles the abstraction ran through an on-law ({:.3g}%) did not trigger "
        "(controller.eps_mean_m {}, eps_var {}) and ended the law unconverged at controller.timeout_s ({} s), so "
        "those on-laws' durations and energies are the timeout's, not the trigger's: loosen eps_mean_m / eps_var so "
        "that the filter can converge",
        t, on_runs, 100.0 * share,
        sc.controller.eps_mean_m, sc.controller.eps_var, sc.controller.timeout_s));
  }
  // The window the abstraction was built with: the same options, parsed by the same code.
  const AbstractionWindow w = resolve_window(sc, build_options(ab));
  const double particles = static_cast<double>(mdp.particles());
  if (w.mode == AbstractionWindow::Mode::automatic && w.epsilon * particles <= 1.0)
    found.warnings.push_back(fmt::format(
        "window auto prunes nothing at {} particles: epsilon {:g} of them is {:.3g} particle(s), so a diagonal would "
        "stop only once none of its particles survive, and the whole triangle was built; give epsilon above 1/N = "
        "{:.3g} (abstraction.window_epsilon or --window-epsilon), a fixed window K, or more particles",
        mdp.particles(), w.epsilon, w.epsilon * particles, 1.0 / particles));
  if (const auto cc = certain_collision(mdp)) {
    const int i = cc->last_decision_point_reached;
    if (i < mdp.waypoints()) {
      const std::string wall = obstacle_between(sc, i);
      found.warnings.push_back(fmt::format(
          "every schedule collides with probability 1: no particle gets past waypoint {} ({}), and all collide on the "
          "way to waypoint {} (trajectory.waypoints[{}]){}; waypoints must be joined by free space, not only lie in it",
          i, i == 0 ? "the initial state" : fmt::format("trajectory.waypoints[{}]", i - 1), i + 1, i,
          wall.empty() ? "" : fmt::format(": the straight line between them crosses obstacle '{}'", wall)));
    } else {
      found.warnings.push_back("every schedule collides with probability 1");
    }
  }
  return found;
}

Findings validation_findings(const Scenario& sc, const std::vector<ValidationResult>& results) {
  Findings found;
  for (const ValidationResult& r : results)
    if (r.timeouts > 0)
      (static_cast<double>(r.timeouts) >= kTimeoutWarningShare * static_cast<double>(r.runs) ? found.warnings
                                                                                           : found.notes)
          .push_back(fmt::format("schedule {}: {} on-laws of its {} closed-loop runs ended at controller.timeout_s "
                                 "({} s) without triggering",
                                 r.name, r.timeouts, r.runs, sc.controller.timeout_s));
  return found;
}

}  // namespace tradeoff::cli

