// The Slurm engine of `tradeoff sweep`: one job array with a task per design to run, each task
// `tradeoff sweep OUT --design-index I` on whichever node Slurm gives it (OUT on a file system
// the nodes share). Submits with sbatch, follows the job with squeue, and leaves the collecting
// of results to the caller, as for the local engine.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tradeoff::sweep {

struct SlurmOptions {
  std::string sbatch = "sbatch";  // a path, or a name looked up in PATH
  std::string partition;          // --partition; empty: the cluster's default
  std::string time_limit;         // --time per task, e.g. 30:00; empty: the partition's
  std::string memory;             // --mem per task, e.g. 4G; empty: the partition's
  std::vector<std::string> extra; // further sbatch options, as given (--slurm-arg)
  unsigned cpus_per_task = 1;     // the design's threads
  bool force = false;             // the tasks rerun finished designs (--force)
  double max_memory_mb = 0;       // passed on to the tasks (--max-memory); 0: their default
  double poll_s = 2.0;
  double command_timeout_s = 120.0;  // for one sbatch / squeue call
  // Tasks per job array: Slurm refuses task numbers at or above its MaxArraySize (1001 by
  // default), so larger sweeps are submitted as several arrays.
  std::size_t array_size = 1000;
};

// One job array: task k runs the design with plan index indices[k] (listed one per line in
// `task_list`), so task numbers stay below Slurm's MaxArraySize whatever the design indices.
struct SlurmArray {
  std::string job_id;
  std::string script;                 // OUT/slurm/sweep-<n>.sbatch
  std::string task_list;              // OUT/slurm/tasks-<n>.txt
  std::vector<std::size_t> indices;
};

struct SlurmSubmission {
  std::vector<SlurmArray> arrays;
  std::string job_ids() const;  // "12" or "12,13"
  // The array job and task number that ran the design with plan index `index`.
  bool task_of(std::size_t index, std::string& job_id, std::size_t& task) const;
  std::size_t tasks() const;
};

// squeue beside sbatch when sbatch is given as a path, else `squeue` from PATH.
std::string squeue_for(const std::string& sbatch);

// Writes OUT/slurm/sweep-<n>.sbatch and tasks-<n>.txt for every array of at most
// opt.array_size designs and submits them in turn, recording each submitted array in
// OUT/slurm/submission.json at once (so a failure half way leaves the submitted ones known).
// ExternalError (with OUT/slurm/sbatch.log) when sbatch is missing, fails, or answers something
// that is not a job id.
SlurmSubmission submit_design_arrays(const std::string& sweep_name, const std::vector<std::size_t>& indices,
                                     const std::string& tradeoff_exe, const std::string& out_dir,
                                     const SlurmOptions& opt);

// OUT/slurm/submission.json: the last submission, for `--collect` (which tasks' logs to read).
void write_submission(const SlurmSubmission& s, const std::string& out_dir);
bool read_submission(const std::string& out_dir, SlurmSubmission& s);

// True while some task of the jobs ("12" or "12,13") is pending or running (squeue lists it).
// ExternalError when squeue cannot be run or fails for another reason than jobs Slurm has forgotten.
bool slurm_job_active(const std::string& job_ids, const SlurmOptions& opt, const std::string& out_dir);
// Polls until the jobs have left the queue, calling `on_poll` after every poll.
void wait_for_slurm_job(const std::string& job_ids, const SlurmOptions& opt, const std::string& out_dir,
                        const std::function<void()>& on_poll);

// A task's log, relative to OUT: logs/slurm-<job>_<task>.log.
std::string slurm_task_log(const std::string& job_id, std::size_t task);

}  // namespace tradeoff::sweep
