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
};

struct SlurmSubmission {
  std::string job_id;
  std::string script;                 // OUT/slurm/sweep.sbatch
  std::vector<std::size_t> indices;   // the array's task indices: design indices in the plan
};

// squeue beside sbatch when sbatch is given as a path, else `squeue` from PATH.
std::string squeue_for(const std::string& sbatch);

// "0-3,7,9-12": Slurm's --array syntax for sorted indices.
std::string array_ranges(const std::vector<std::size_t>& indices);

// Writes OUT/slurm/sweep.sbatch and submits it. ExternalError (with OUT/slurm/sbatch.log) when
// sbatch is missing, fails, or answers something that is not a job id.
SlurmSubmission submit_design_array(const std::string& sweep_name, const std::vector<std::size_t>& indices,
                                    const std::string& tradeoff_exe, const std::string& out_dir,
                                    const SlurmOptions& opt);

// OUT/slurm/submission.json: the last submission, for `--collect` (which tasks' logs to read).
void write_submission(const SlurmSubmission& s, const std::string& out_dir);
bool read_submission(const std::string& out_dir, SlurmSubmission& s);

// True while some task of the job is pending or running (squeue lists it). ExternalError when
// squeue cannot be run or fails for another reason than a job Slurm has forgotten.
bool slurm_job_active(const std::string& job_id, const SlurmOptions& opt, const std::string& out_dir);
// Polls until the job has left the queue, calling `on_poll` after every poll.
void wait_for_slurm_job(const std::string& job_id, const SlurmOptions& opt, const std::string& out_dir,
                        const std::function<void()>& on_poll);

// A task's log, relative to OUT: logs/slurm-<job>_<index>.log.
std::string slurm_task_log(const std::string& job_id, std::size_t index);

}  // namespace tradeoff::sweep
