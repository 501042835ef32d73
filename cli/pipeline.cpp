#include "cli/pipeline.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <ostream>

#include "abstraction/mdp_json.h"
#include "abstraction/window_gap.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/progress.h"
#include "exporters/export_all.h"
#include "solver/reference_schedules.h"

namespace tradeoff::cli {

void add_abstraction_options(po::options_description& opts, AbstractionOptions& ab) {
  opts.add_options()
      ("particles,N", po::value(&ab.particles), "particles per belief (default: the scenario's)")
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
      ("quiet,q", po::bool_switch(&ab.quiet), "no progress display on stderr");
}

void write_scenario_stamp(const std::string& dir, const Scenario& sc) {
  write_file_atomically((std::filesystem::path(dir) / "scenario.hash").string(), sc.source_hash + "\n");
}

void check_output_reuse(const std::string& out_dir, const Scenario& sc, bool force) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(out_dir) / "scenario.hash");
  std::string previous;
  if (in && std::getline(in, previous) && !previous.empty() && previous != sc.source_hash && !force)
    throw InputError(out_dir, 0, "-o",
                     "this output directory holds results of another scenario (hash " + previous +
                         "); expected a fresh directory, or --force to overwrite");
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

void write_all_exports(const TriangularMdp& mdp, const Scenario& sc, const std::string& out_dir, bool robust) {
  exporters::ExportOptions options;
  options.properties.duration_objective = exporters::scenario_has_duration_objective(sc);
  exporters::ExportFormats formats = exporters::ExportFormats::all();
  formats.robust = robust;
  options.schedules = reference_fixed_schedules(mdp);
  const auto result = exporters::export_all(mdp, out_dir, formats, options);
  for (const std::string& note : result.notes) std::cerr << "note: " << note << "\n";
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
  return {fixed_schedule(mdp, "sigma_on", Policy::deterministic(mdp, sigma_on_choices(mdp))),
          fixed_schedule(mdp, "sigma_off", Policy::deterministic(mdp, sigma_off_choices(mdp)))};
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
    out << fmt::format("warning       {} particles hit controller.timeout_s in an on-law\n",
                       mdp.provenance().timeouts);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace tradeoff::cli
