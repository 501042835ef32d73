// Steps shared by several subcommands (abstract, export, pareto, run): the abstraction options,
// the output-directory guard (reuse only for the same scenario or with --force), building the
// MDP with progress, writing every export format, and the summary lines.
#pragma once

#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario.h"
#include "abstraction/triangular_mdp.h"
#include "cli/console.h"
#include "cli/options.h"
#include "exporters/robust_model_writer.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/schedule.h"
#include "validation/monte_carlo.h"

namespace tradeoff::cli {

struct AbstractionOptions {
  std::uint64_t particles = 0;  // 0: scenario value
  std::uint64_t seed = 0;
  bool seed_set = false;
  unsigned threads = 0;         // 0: every core
  double max_memory_mb = 0;     // 0: half of physical memory
  bool force = false;
  bool quiet = false;
  std::string window;            // --window (empty: the scenario's)
  std::string window_epsilon;    // --window-epsilon (empty: the scenario's)
  std::size_t max_memory_bytes() const;  // the cap in bytes (the default resolved)
};

// --max-memory MiB in bytes; 0 gives the default, half of physical memory.
std::size_t memory_cap_bytes(double max_memory_mb);

void add_abstraction_options(po::options_description& opts, AbstractionOptions& ab);

// An existing OUT made from a different scenario (by its hash, kept in OUT/scenario.hash) is
// refused (InputError) unless `force`, or unless it is the same scenario edited: the copy in
// OUT/scenario.yaml has the same `name`. Call it with OUT locked (a StagedDirectory of OUT alive);
// the command then stamps its staging folder with write_scenario_stamp (and write_scenario_copy
// where it writes an MDP, so that later commands on OUT find the scenario).
void check_output_reuse(const std::string& out_dir, const Scenario& sc, bool force);
void write_scenario_stamp(const std::string& dir, const Scenario& sc);
void write_scenario_copy(const std::string& dir, const std::string& scenario_path);

// Every file and folder that commands write into OUT from its MDP (docs/outputs.md). A command
// that writes a new MDP (abstract, run, pareto or export of a scenario) replaces this whole set
// (StagedDirectory::replace_output_set): nothing derived from an earlier MDP stays beside it.
const std::vector<std::string>& mdp_derived_outputs();

TriangularMdp abstract_scenario(const Scenario& sc, const AbstractionOptions& ab, BuildStats* stats);
// Refuses (InputError) what abstract_scenario would refuse for memory; call it before
// creating the output directory so that a refused run leaves no file behind.
void check_abstraction_memory(const Scenario& sc, const AbstractionOptions& ab);

// Every model format of exporters/ into OUT (model.prism, model.props, games, explicit, dot,
// model-sched.prism with sigma_on and sigma_off and, unless `robust` is false, the interval MDP;
// `run` writes that one itself, with its schedules, and rewrites model-sched.prism with them).
void write_all_exports(const TriangularMdp& mdp, const Scenario& sc, const std::string& out_dir, const Console& console,
                       bool robust = true);

// A schedule as the robust model writer takes it (its probabilities per state and choice).
exporters::FixedSchedule fixed_schedule(const TriangularMdp& mdp, const std::string& name, const Policy& policy);

// The schedules of model-sched.prism that need no front: sigma_on, sigma_off (sched = 1, 2); with
// several modules sigma_on:FIRST, sigma_off, then sigma_on:NAME of the others (sched = 3..); none
// for a general MDP.
std::vector<exporters::FixedSchedule> reference_fixed_schedules(const TriangularMdp& mdp);

// `run`'s model-sched.prism: its validated schedules (sched = 1.. as in model-robust.prism), then
// each vertex of the front as "Pareto vertex K" (K as in pareto.csv). Returns the files' paths.
std::vector<std::string> write_run_schedule_model(const TriangularMdp& mdp,
                                                  std::vector<exporters::FixedSchedule> validated,
                                                  const ParetoFront& front, const std::string& out_dir);

// `schedule`'s DTMC of the schedule it wrote to schedule_path (.csv): <stem>.prism and <stem>.props
// beside it, for PRISM's P=? / R=? queries. Returns their paths.
std::vector<std::string> write_schedule_model_beside(const TriangularMdp& mdp, const Schedule& schedule,
                                                     const std::string& name, const std::string& schedule_path);

// --held-out: a second MDP of the same scenario and particle count on independent random streams,
// written as OUT/mdp-held-out.json, on which the chosen schedules are evaluated again
// (docs/uncertainty.md, "Held-out predictions").
inline constexpr const char* kHeldOutMdpFile = "mdp-held-out.json";
struct HeldOutOptions {
  bool enabled = false;
  std::uint64_t seed = 0;  // --held-out-seed; default the main seed + 1
  bool seed_set = false;
};
void add_held_out_options(po::options_description& opts, HeldOutOptions& held);
// The held-out seed for an abstraction with `main_seed`; InputError (--held-out-seed) if they are equal.
std::uint64_t held_out_seed(const HeldOutOptions& held, std::uint64_t main_seed);
TriangularMdp abstract_held_out(const Scenario& sc, AbstractionOptions ab, std::uint64_t seed);
// Reads OUT/mdp-held-out.json and checks that it is a held-out MDP of `main`: same scenario and
// particle count, another seed. InputError naming the file otherwise, or when it is missing.
TriangularMdp read_held_out_mdp(const std::string& out_dir, const TriangularMdp& main, std::size_t max_memory_bytes);

// Wall time since `t` in seconds, for the commands' timing lines.
double seconds_since(std::chrono::steady_clock::time_point t);

void print_abstraction_summary(std::ostream& out, const Scenario& sc, const TriangularMdp& mdp,
                               const BuildStats& stats);

// What a command found that may make its results other than what was asked (docs/outputs.md, "On
// the terminal"): warnings (shown also under --quiet, and `run` repeats them at the top of
// report.md) and notes of the same kind too small to matter (dropped by --quiet).
struct Findings {
  std::vector<std::string> warnings, notes;
  void print(const Console& console) const;
  void add(const Findings& other);
};
// On-law particles that hit controller.timeout_s (a warning from 0.1% of the on-law runs, a note
// below), an automatic window that cannot prune at this particle count, a route on which every
// schedule collides.
Findings abstraction_findings(const Scenario& sc, const AbstractionOptions& ab, const TriangularMdp& mdp);
// Closed-loop runs whose on-law hit controller.timeout_s, per schedule (a warning from 0.1% of
// its runs, a note below).
Findings validation_findings(const Scenario& sc, const std::vector<ValidationResult>& results);

}  // namespace tradeoff::cli
