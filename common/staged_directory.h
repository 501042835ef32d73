// StagedDirectory: every command that writes an output directory (`abstract`, `export`,
// `pareto`, `simulate`, `run`, `compare`, `schedule`; `crosscheck` only for the lock) writes its
// files into a hidden staging folder inside it and moves them all in at the end, holding a lock on
// the directory meanwhile.
#pragma once

#include <string>
#include <vector>

namespace tradeoff {

// Constructed, it creates the output directory if missing, takes an exclusive lock on it
// (flock on the directory itself, released when the object dies or the process does, also by
// SIGKILL) or throws OutputBusyError if another process holds it, removes what dead processes
// left (every other `.partial-*` staging folder: only a lock holder makes one; `NAME.tmp.PID`
// temporaries of processes that no longer exist), and creates its own staging folder. On a file
// system without flock (some network file systems) it works unlocked and removes nothing.
// Interrupted (SIGINT/SIGTERM, an exception) before commit(), the output directory keeps every
// previous file byte for byte and the staging folder disappears; commit() marks the staging
// folder complete and moves the staged files over their final names (one rename each, with
// SIGINT/SIGTERM held back meanwhile). A commit cut short (SIGKILL, a failing rename) leaves the
// marked folder; the next command on the directory moves its remaining files in before anything
// else, so the directory ends with one run's outputs whole, never a mix of two runs. Files the
// command does not write stay as they were. Failures of the system throw EnvironmentError.
class StagedDirectory {
 public:
  // The staging folder is `final_dir/.partial-<pid>`.
  explicit StagedDirectory(const std::string& final_dir);
  ~StagedDirectory();  // removes the staging folder unless commit() succeeded; releases the lock
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::string& path() const { return staging_; }  // where to write
  const std::string& final_path() const { return final_; }
  // The path a file staged at `staged_file` (below path()) will have after commit().
  std::string final_path_of(const std::string& staged_file) const;
  void commit();  // throws EnvironmentError if a file cannot be moved
  // The command writes a whole new output set: the earlier outputs `names` (file or folder names
  // relative to the directory) that it does not stage again are removed when it commits, also by
  // the next command when a commit was cut short, so that nothing derived from an earlier MDP is
  // left beside a new one. Files not named stay.
  void replace_output_set(const std::vector<std::string>& names);

 private:
  std::string final_;
  std::string staging_;
  int lock_fd_ = -1;
  bool committed_ = false;
  bool moving_in_ = false;  // commit() has marked the folder complete
  int slot_ = -1;  // this folder's entry in the table the signal handler reads
};

// How long a StagedDirectory waits for another process's lock on its directory before throwing
// OutputBusyError: 0 (the default) not at all, infinity for as long as it takes. Set once per
// process, from --wait-lock or TRADEOFF_WAIT_LOCK (cli/options.h).
void set_lock_wait_seconds(double seconds);

// Removes the staging folder of every StagedDirectory not yet committed; async-signal-safe
// (main's signal handler calls it).
void remove_staged_directories();

}  // namespace tradeoff
