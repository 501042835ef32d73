// What OUT holds of a sweep's designs: which are finished (their result file carries the plan's
// key), and the summary's row of each, failed ones with what their log says; rebuilt from the
// design directories, the local engine's outcomes and the Slurm submission alone.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sweep/design_plan.h"
#include "sweep/local_engine.h"
#include "sweep/sweep_summary.h"

namespace tradeoff::sweep {

std::string design_dir(const std::string& out_dir, const Design& d);  // OUT/designs/<id>
bool design_finished(const std::string& out_dir, const Design& d);

// The last "tradeoff: error:" line of a log (without that prefix): what a failed design said.
std::string error_in_log(const std::string& path);

// One row per planned design. `outcomes` are this invocation's local runs (by id);
// `slurm_job_running` says the recorded Slurm job still has tasks queued or running, whose
// designs are then not run yet rather than failed. A finished design whose requirements differ
// from the plan's is answered again from its mdp.json (read within `memory_cap`) and its result
// file rewritten.
std::vector<SweepRow> collect_rows(const SweepPlan& plan, const std::string& out_dir,
                                   const std::map<std::string, TaskOutcome>& outcomes, std::size_t memory_cap,
                                   bool slurm_job_running);

}  // namespace tradeoff::sweep
