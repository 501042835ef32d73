#include "sweep/sweep_collect.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "abstraction/mdp_json.h"
#include "sweep/design_result.h"
#include "sweep/slurm_engine.h"

namespace tradeoff::sweep {

namespace fs = std::filesystem;

std::string design_dir(const std::string& out_dir, const Design& d) {
  return (fs::path(out_dir) / "designs" / d.id).string();
}

bool design_finished(const std::string& out_dir, const Design& d) {
  const auto r = read_design_result(design_dir(out_dir, d));
  return r && r->key == d.key;
}

std::string error_in_log(const std::string& path) {
  std::ifstream in(path);
  std::string line, found;
  while (std::getline(in, line))
    if (line.rfind("tradeoff: error: ", 0) == 0) found = line.substr(17);
  return found;
}

std::vector<SweepRow> collect_rows(const SweepPlan& plan, const std::string& out_dir,
                                   const std::map<std::string, TaskOutcome>& outcomes, std::size_t memory_cap,
                                   bool slurm_job_running) {
  const fs::path out(out_dir);
  SlurmSubmission sub;
  const bool have_sub = read_submission(out_dir, sub);
  std::vector<SweepRow> rows;
  for (const Design& d : plan.designs) {
    SweepRow row;
    row.design = &d;
    const fs::path dir = design_dir(out_dir, d);
    auto r = read_design_result(dir.string());
    std::string job;  // the Slurm array and task that ran the design, if one did
    std::size_t task = 0;
    const bool in_sub = have_sub && sub.task_of(d.index, job, task);
    auto failed = [&](const std::string& log, const std::string& what) {
      row.status = DesignStatus::failed;
      row.log = log;
      const std::string said = error_in_log((out / log).string());
      row.failure = what + (said.empty() ? "" : ": " + said);
    };
    if (r && r->key == d.key) {
      if (r->answers.requirements_text != plan.requirements_text) {
        // The requirements changed since the design ran: the same MDP answers the new ones.
        const TriangularMdp mdp = read_mdp_json((dir / "mdp.json").string(), memory_cap);
        r->answers = answer_requirements(mdp, plan.requirements, plan.requirements_text);
        write_design_result(*r, dir.string());
      }
      row.status = DesignStatus::done;
      row.result = std::move(r);
    } else if (auto o = outcomes.find(d.id); o != outcomes.end() && !o->second.ok) {
      failed(o->second.log, o->second.failure);
    } else if (in_sub) {
      if (slurm_job_running)
        row.failure = fmt::format("queued or running in Slurm job {}", job);  // not run yet
      else if (fs::exists(out / slurm_task_log(job, task)))
        failed(slurm_task_log(job, task), fmt::format("Slurm task {}_{} ended without a result", job, task));
    } else if (fs::exists(out / design_log_path(d.id))) {
      failed(design_log_path(d.id), "ended without a result");
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace tradeoff::sweep
