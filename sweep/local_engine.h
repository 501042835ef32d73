// The local engine of `tradeoff sweep`: runs designs as separate `tradeoff sweep OUT --design ID`
// processes, as many at once as the cores allow given each design's own threads, so the
// machine's cores stay busy without being oversubscribed. A failing design does not stop the rest.
#pragma once

#include <string>
#include <vector>

namespace tradeoff::sweep {

struct DesignTask {
  std::string id;
  double cost = 1.0;  // relative expected run time: the most expensive start first
};

struct TaskOutcome {
  std::string id;
  bool ok = false;
  std::string failure;  // what happened, when not ok
  std::string log;      // the design's log, relative to OUT
  double wall_s = 0.0;
};

struct LocalEngineOptions {
  std::string tradeoff_exe;   // this program
  std::string out_dir;
  unsigned cores = 1;         // cores to use in all
  unsigned threads_per_design = 1;
  bool force = false;         // rerun finished designs
  double max_memory_mb = 0;   // passed on (--max-memory); 0: the designs' default
  std::size_t designs_total = 0;   // for the progress line: planned designs
  std::size_t designs_done = 0;    // already finished before this run
};

// Returns one outcome per task, in the tasks' order.
std::vector<TaskOutcome> run_designs_locally(const std::vector<DesignTask>& tasks, const LocalEngineOptions& opt);

// The logs of designs: OUT/logs/<id>.log.
std::string design_log_path(const std::string& id);

}  // namespace tradeoff::sweep
