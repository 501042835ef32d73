#include "sweep/local_engine.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <filesystem>
#include <fmt/format.h>
#include <mutex>
#include <numeric>

#include "common/progress.h"
#include "common/worker_threads.h"
#include "driver/process_runner.h"

namespace tradeoff::sweep {

namespace fs = std::filesystem;

std::string design_log_path(const std::string& id) { return "logs/" + id + ".log"; }

std::vector<TaskOutcome> run_designs_locally(const std::vector<DesignTask>& tasks, const LocalEngineOptions& opt) {
  std::vector<TaskOutcome> outcomes(tasks.size());
  if (tasks.empty()) return outcomes;
  fs::create_directories(fs::path(opt.out_dir) / "logs");
  // Longest first: with equal slots the last designs to start are the short ones, so the cores
  // run out of work together (LPT scheduling), not one long design after the others are done.
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tasks[a].cost > tasks[b].cost; });
  const unsigned threads = std::max(1u, opt.threads_per_design);
  const unsigned slots = static_cast<unsigned>(
      std::min<std::size_t>(tasks.size(), std::max(1u, opt.cores / threads)));
  std::atomic<std::size_t> next{0}, ended{0};
  Progress progress("sweep", opt.designs_total, "designs");
  if (opt.designs_done > 0) progress.advance(opt.designs_done);
  auto worker = [&](unsigned t) {
    if (t == 0) {
      // Designs take minutes: the line's clock and time left move on between them too.
      while (ended < order.size()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        progress.advance(0);
      }
      return;
    }
    for (std::size_t k = next++; k < order.size(); k = next++) {
      const DesignTask& t = tasks[order[k]];
      TaskOutcome& o = outcomes[order[k]];
      o.id = t.id;
      o.log = design_log_path(t.id);
      ProcessSpec spec;
      spec.argv = {opt.tradeoff_exe, "sweep", opt.out_dir, "--design", t.id, "-j", std::to_string(threads), "-q"};
      if (opt.force) spec.argv.push_back("--force");
      if (opt.max_memory_mb > 0) {
        spec.argv.push_back("--max-memory");
        spec.argv.push_back(fmt::format("{}", opt.max_memory_mb));
      }
      spec.log_path = (fs::path(opt.out_dir) / o.log).string();
      try {
        const ProcessResult r = run_process(spec);
        o.wall_s = r.elapsed_s;
        o.ok = r.status == ProcessStatus::exited && r.exit_code == 0;
        if (!o.ok) o.failure = "tradeoff run of the design: " + describe(r, 0.0);
      } catch (const std::exception& e) {
        // Its log cannot be created (no space, permission): this design fails, the others go on.
        o.ok = false;
        o.failure = std::string("could not start the design: ") + e.what();
      }
      progress.advance();
      ++ended;
    }
  };
  // Thread 0 keeps the progress line moving; threads 1..slots run the designs.
  run_worker_threads(slots + 1, worker, [&] {
    next = order.size();
    ended = order.size();
  });
  return outcomes;
}

}  // namespace tradeoff::sweep
