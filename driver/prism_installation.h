// Finding an external PRISM or PRISM-games and reading its version: the command-line path
// (--prism / --prism-games), then the environment variable (TRADEOFF_PRISM /
// TRADEOFF_PRISM_GAMES), then `prism` in PATH. Both programs are called `prism`; the banner
// tells them apart. Running models through it is prism_runner.h's job.
#pragma once

#include <string>

namespace tradeoff {

enum class PrismProgram { prism, prism_games };

// "PRISM" / "PRISM-games" (the banner names); option and variable names for messages.
const char* program_name(PrismProgram program);
const char* program_option(PrismProgram program);       // "--prism", "--prism-games"
const char* program_environment(PrismProgram program);  // "TRADEOFF_PRISM", ...

struct PrismInstallation {
  PrismProgram program = PrismProgram::prism;
  std::string executable;  // absolute path of the `prism` launcher script
  std::string version;     // "4.10.2-dev", "3.2.5-dev"
  std::string found_by;    // "--prism", "TRADEOFF_PRISM", "PATH": where the path came from

  // "PRISM 4.10.2-dev": how outputs record the solver.
  std::string label() const;
};

struct PrismLocateOptions {
  std::string explicit_path;  // from --prism / --prism-games; empty if not given
  // A directory for the version probe's log (it is kept there as prism-version.log).
  std::string scratch_dir;
  double timeout_s = 120.0;
};

// Resolves a user-given path: the launcher itself, an installation directory holding
// bin/prism, or a source checkout holding prism/bin/prism. Empty if none of these exists.
std::string resolve_prism_path(const std::string& path);

// Finds the program and reads its version by running `prism -version` (about 1 s: the JVM).
// Throws ExternalError when nothing is found (the message says how to point the tool at an
// installation), when the program found is the other one (PRISM where PRISM-games is needed),
// or when it does not run.
PrismInstallation locate_prism(PrismProgram program, const PrismLocateOptions& options);

// Parses the output of `prism -version` ("PRISM-games version 3.2.5-dev") or a banner
// ("Version: 4.10.2-dev"); returns {program, version}, empty strings if not recognised.
struct PrismVersionInfo {
  std::string program;
  std::string version;
};
PrismVersionInfo parse_version_output(const std::string& text);

}  // namespace tradeoff
