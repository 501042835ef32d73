// run_process: starts an external program (PRISM, PRISM-games) from an argument vector — never
// through a shell — in its own process group and working directory, with its output kept in a
// log file and a timeout that kills the whole group. It reports what happened as a status; it
// does not interpret the program's output (see prism_log.h for that).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tradeoff {

struct ProcessSpec {
  // argv[0] is the executable: a path (used as is) or a bare name (searched in PATH by execvp).
  std::vector<std::string> argv;
  std::string working_dir;  // must exist; empty = the caller's
  std::string log_path;     // stdout and stderr both go here (truncated first)
  double timeout_s = 0.0;   // wall-clock limit; <= 0 means none
  // Added to (or replacing in) the caller's environment.
  std::vector<std::pair<std::string, std::string>> extra_env;
  // After SIGTERM on timeout, how long the group gets before SIGKILL.
  double kill_grace_s = 2.0;
};

enum class ProcessStatus {
  exited,           // exit_code is valid
  signaled,         // killed by a signal we did not send (term_signal)
  timed_out,        // ran past timeout_s; the whole process group was killed
  failed_to_start,  // fork/exec/chdir failed; start_error says why
};

struct ProcessResult {
  ProcessStatus status = ProcessStatus::failed_to_start;
  int exit_code = -1;
  int term_signal = 0;
  double elapsed_s = 0.0;
  std::string start_error;
  int pid = 0;  // the child's pid, which was also its process group id (0 if never started)
};

// Runs the program to completion (or timeout). On return no process of the child's process
// group is left running and the child has been reaped. The child also receives SIGKILL if the
// calling thread dies first (PR_SET_PDEATHSIG), so an interrupted tradeoff leaves no Java behind.
// The first call makes this process a child subreaper (PR_SET_CHILD_SUBREAPER), so processes
// the child leaves behind are re-parented here and reaped instead of lingering as zombies.
// Throws ExternalError only if the log file cannot be created; everything else is a status.
ProcessResult run_process(const ProcessSpec& spec);

// "exit code 1", "killed by signal 9 (Killed)", "timed out after 5 s", "could not start: ...".
std::string describe(const ProcessResult& result, double timeout_s);

// Kills the process groups of every run_process call still in progress (SIGKILL). Safe to call
// from a signal handler; `main` may call it on SIGINT/SIGTERM.
void kill_running_processes() noexcept;

}  // namespace tradeoff
