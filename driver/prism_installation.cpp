// Locating PRISM: a fixed search order and one probe run per lookup. The probe's log is kept
// so that a launcher that fails (no Java, broken installation) can be diagnosed from it.
#include "driver/prism_installation.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <fmt/format.h>

#include "common/input_error.h"
#include "driver/prism_explicit_files.h"
#include "driver/prism_log.h"
#include "driver/process_runner.h"

namespace tradeoff {
namespace fs = std::filesystem;
namespace {

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
}

std::string search_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    fs::path candidate = fs::path(dir) / name;
    if (is_executable_file(candidate)) return fs::absolute(candidate).string();
  }
  return "";
}

std::string how_to_point(PrismProgram program) {
  return fmt::format(
      "give the path of its launcher (or installation directory) with {} PATH, or set {}=PATH, "
      "or put its bin/ directory in PATH; install {} from {} and build it with 'make' in its "
      "prism/ directory",
      program_option(program), program_environment(program), program_name(program),
      program == PrismProgram::prism ? "https://github.com/prismmodelchecker/prism"
                                     : "https://github.com/prismmodelchecker/prism-games");
}

}  // namespace

const char* program_name(PrismProgram program) {
  return program == PrismProgram::prism ? "PRISM" : "PRISM-games";
}
const char* program_option(PrismProgram program) {
  return program == PrismProgram::prism ? "--prism" : "--prism-games";
}
const char* program_environment(PrismProgram program) {
  return program == PrismProgram::prism ? "TRADEOFF_PRISM" : "TRADEOFF_PRISM_GAMES";
}

std::string PrismInstallation::label() const {
  return fmt::format("{} {}", program_name(program), version);
}

std::string resolve_prism_path(const std::string& path) {
  if (path.empty()) return "";
  fs::path p(path);
  std::error_code ec;
  for (const fs::path& candidate : {p, p / "bin" / "prism", p / "prism" / "bin" / "prism"}) {
    if (is_executable_file(candidate)) return fs::absolute(candidate, ec).string();
  }
  return "";
}

PrismVersionInfo parse_version_output(const std::string& text) {
  PrismVersionInfo info;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    for (const char* program : {"PRISM-games", "PRISM"}) {
      std::string prefix = std::string(program) + " version ";
      if (line.compare(0, prefix.size(), prefix) == 0) {
        std::istringstream rest(line.substr(prefix.size()));
        rest >> info.version;
        info.program = program;
        return info;
      }
    }
  }
  // Fall back to the banner of a normal run.
  PrismLog log = parse_prism_log(text);
  info.program = log.program;
  info.version = log.version;
  return info;
}

PrismInstallation locate_prism(PrismProgram program, const PrismLocateOptions& options) {
  PrismInstallation found;
  found.program = program;
  std::string given;
  if (!options.explicit_path.empty()) {
    given = options.explicit_path;
    found.found_by = program_option(program);
  } else if (const char* env = std::getenv(program_environment(program));
             env != nullptr && *env != '\0') {
    given = env;
    found.found_by = program_environment(program);
  }
  if (!given.empty()) {
    found.executable = resolve_prism_path(given);
    if (found.executable.empty()) {
      throw ExternalError(fmt::format(
          "{} not found: '{}' (from {}) is neither an executable nor a directory holding "
          "bin/prism or prism/bin/prism; {}",
          program_name(program), given, found.found_by, how_to_point(program)));
    }
  } else {
    found.executable = search_path("prism");
    found.found_by = "PATH";
    if (found.executable.empty()) {
      throw ExternalError(fmt::format("{} not found (no {} option, {} unset, no 'prism' in PATH); {}",
                                      program_name(program), program_option(program),
                                      program_environment(program), how_to_point(program)));
    }
  }

  std::string scratch = options.scratch_dir.empty() ? fs::temp_directory_path().string()
                                                    : options.scratch_dir;
  fs::create_directories(scratch);
  ProcessSpec spec;
  spec.argv = {found.executable, "-version"};
  spec.working_dir = scratch;
  spec.log_path = (fs::path(scratch) / (program == PrismProgram::prism ? "prism-version.log"
                                                                       : "prism-games-version.log"))
                      .string();
  spec.timeout_s = options.timeout_s;
  ProcessResult run = run_process(spec);
  std::string output = read_text_file(spec.log_path, "PRISM version");
  if (run.status != ProcessStatus::exited || run.exit_code != 0) {
    throw ExternalError(fmt::format("'{}' -version failed ({}); found through {}",
                                    found.executable, describe(run, options.timeout_s),
                                    found.found_by),
                        spec.log_path);
  }
  PrismVersionInfo info = parse_version_output(output);
  if (info.version.empty()) {
    throw ExternalError(fmt::format("'{}' (found through {}) does not look like PRISM: "
                                    "'-version' printed no 'PRISM version ...' line",
                                    found.executable, found.found_by),
                        spec.log_path);
  }
  if (info.program != program_name(program)) {
    throw ExternalError(
        fmt::format("'{}' (found through {}) is {} {}, but {} is needed here; {}",
                    found.executable, found.found_by, info.program, info.version,
                    program_name(program), how_to_point(program)),
        spec.log_path);
  }
  found.version = info.version;
  return found;
}

}  // namespace tradeoff
