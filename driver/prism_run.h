// run_prism: one checked run of PRISM or PRISM-games in its own directory OUT/prism/<run-name>/
// (inputs, outputs and the whole console log `prism.log` side by side), with the timeout and
// Java memory options of PrismOptions. Every failure — could not start, non-zero exit, killed,
// timed out, out of memory, a Java exception, an `Error:` line — is an ExternalError whose
// message names the log. Interpreting the answers is the caller's job (prism_results.h).
#pragma once

#include <string>
#include <vector>

#include "driver/prism_installation.h"
#include "driver/prism_log.h"
#include "driver/process_runner.h"

namespace tradeoff {

struct PrismOptions {
  std::string prism_path;        // --prism (empty: TRADEOFF_PRISM, then PATH)
  std::string prism_games_path;  // --prism-games (empty: TRADEOFF_PRISM_GAMES, then PATH)
  double timeout_s = 600.0;      // --prism-timeout, per run (the version probe included)
  std::string java_max_mem;      // --prism-javamaxmem, e.g. "4g": passed as -javamaxmem
  std::vector<std::string> extra_args;  // appended verbatim to every model-checking run
};

// Checks what the user gave (timeout > 0, -javamaxmem syntax "<digits>[kmg]") and returns every
// problem at once (empty if none), each naming its option.
std::vector<std::string> validate(const PrismOptions& options);

struct PrismRun {
  std::string run_dir;   // absolute
  std::string log_path;  // run_dir/prism.log
  PrismLog log;
  ProcessResult process;
};

// The directory of run `run_name` under out_dir/prism/, emptied and created. `run_name` must be
// a plain name (letters, digits, '-', '_', '.').
std::string prepare_run_directory(const std::string& out_dir, const std::string& run_name);

// Runs `installation` with `args` (model and property arguments, relative to the run directory
// or absolute) plus -javamaxmem and the extra arguments. Throws ExternalError on any failure
// listed above; returns the parsed log otherwise (warnings are in log.warnings).
PrismRun run_prism(const PrismInstallation& installation, const std::string& run_dir,
                   const std::vector<std::string>& args, const PrismOptions& options);

// Finds the program as configured in `options`; the probe log goes to out_dir/prism/.
PrismInstallation locate(PrismProgram program, const PrismOptions& options,
                         const std::string& out_dir);

}  // namespace tradeoff
