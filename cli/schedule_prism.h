// The two ways `tradeoff schedule` takes its schedule from PRISM: PRISM's LP strategy for a
// query (--solver prism; checked against the query's constraints on our MDP and, with --repair,
// replaced by the embedded exact LP's schedule when it misses one), and an adversary file a user
// exported by hand (--from-adversary FILE [--adversary-states FILE.sta]).
#pragma once

#include <string>

#include "abstraction/triangular_mdp.h"
#include "cli/console.h"
#include "driver/prism_run.h"
#include "solver/policy.h"
#include "solver/query.h"

namespace tradeoff::cli {

struct ScheduleFromPrism {
  bool written = false;  // false: nothing to write (PRISM found the query infeasible)
  Policy policy;
  std::string what;     // "PRISM's LP strategy for ..." (the `schedule:` line)
  std::string comment;  // first lines of schedule.csv, each "# ...\n"
};

// Prints PRISM's answer (console.out(); why nothing is written and a repair, console.result()) and
// every constraint the strategy misses as a warning.
ScheduleFromPrism schedule_by_prism_lp(const TriangularMdp& mdp, const Query& query, const PrismOptions& options,
                                       const std::string& out_dir, bool repair, const Console& console);

// --vertex / --mix pick vertices of the front OUT/pareto.json describes; when that front is
// PRISM-games' (its "solver" is not "embedded"), its vertices have no schedules and the embedded
// front's K-th vertex need not be its K-th: refused (InputError naming pareto.json, exit 2).
void require_front_with_schedules(const std::string& out_dir, const std::string& option);

// Reads and checks the adversary (driver/adversary_import.h); InputError naming file and line.
ScheduleFromPrism schedule_from_adversary(const TriangularMdp& mdp, const std::string& adversary_path,
                                          const std::string& states_path, const Console& console);

}  // namespace tradeoff::cli
