// One checked PRISM run. The order of the checks matters for the message a user sees: a start
// failure or timeout first, then a Java virtual machine that did not start, then out-of-memory
// (Java may exit 1 or 0 after it), then `Error:` lines (PRISM exits 0 after most of them), then a
// crash or exit code.
#include "driver/prism_run.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>

#include <fmt/format.h>

#include "common/input_error.h"

namespace tradeoff {
namespace fs = std::filesystem;

std::vector<std::string> validate(const PrismOptions& options) {
  std::vector<std::string> problems;
  if (!(options.timeout_s > 0.0)) {
    problems.push_back(fmt::format("--prism-timeout must be a positive number of seconds, got {}",
                                   options.timeout_s));
  }
  if (!options.java_max_mem.empty() &&
      !std::regex_match(options.java_max_mem, std::regex("[0-9]+[kmgKMG]?"))) {
    problems.push_back(fmt::format(
        "--prism-javamaxmem must look like 512m or 4g (digits and k, m or g), got '{}'",
        options.java_max_mem));
  }
  return problems;
}

std::string prepare_run_directory(const std::string& out_dir, const std::string& run_name) {
  if (run_name.empty() || !std::regex_match(run_name, std::regex("[A-Za-z0-9_.-]+")) ||
      run_name == "." || run_name == "..") {
    throw std::invalid_argument("bad PRISM run name '" + run_name + "'");
  }
  fs::path dir = fs::absolute(fs::path(out_dir) / "prism" / run_name);
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw ExternalError(fmt::format("cannot create the PRISM run directory '{}': {}",
                                    dir.string(), ec.message()));
  }
  return dir.string();
}

PrismInstallation locate(PrismProgram program, const PrismOptions& options,
                         const std::string& out_dir) {
  // One probe per program and configuration per process: each costs a JVM start.
  static std::mutex mutex;
  static std::map<std::string, PrismInstallation> cache;
  const char* env = std::getenv(program_environment(program));
  const char* path = std::getenv("PATH");
  std::string key = fmt::format("{}\n{}\n{}\n{}", static_cast<int>(program),
                                program == PrismProgram::prism ? options.prism_path
                                                               : options.prism_games_path,
                                env ? env : "", path ? path : "");
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  PrismLocateOptions locate_options;
  locate_options.explicit_path =
      program == PrismProgram::prism ? options.prism_path : options.prism_games_path;
  locate_options.scratch_dir = (fs::absolute(fs::path(out_dir)) / "prism").string();
  locate_options.timeout_s = options.timeout_s;
  PrismInstallation found = locate_prism(program, locate_options);
  cache.emplace(key, found);
  return found;
}

PrismRun run_prism(const PrismInstallation& installation, const std::string& run_dir,
                   const std::vector<std::string>& args, const PrismOptions& options) {
  PrismRun run;
  run.run_dir = run_dir;
  run.log_path = (fs::path(run_dir) / "prism.log").string();
  ProcessSpec spec;
  spec.argv.push_back(installation.executable);
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  if (!options.java_max_mem.empty()) {
    spec.argv.push_back("-javamaxmem");
    spec.argv.push_back(options.java_max_mem);
  }
  spec.argv.insert(spec.argv.end(), options.extra_args.begin(), options.extra_args.end());
  spec.working_dir = run_dir;
  spec.log_path = run.log_path;
  spec.timeout_s = options.timeout_s;
  run.process = run_process(spec);

  const std::string who = installation.label();
  const std::string process = describe(run.process, options.timeout_s);
  if (run.process.status == ProcessStatus::failed_to_start) {
    throw ExternalError(fmt::format("{} ({}) did not start: {}", who, installation.executable,
                                    process),
                        run.log_path);
  }
  if (run.process.status == ProcessStatus::timed_out) {
    throw ExternalError(fmt::format("{} {}; raise --prism-timeout or use a smaller model", who,
                                    process),
                        run.log_path);
  }
  run.log = read_prism_log(run.log_path);
  if (run.log.jvm_failed) {
    throw ExternalError(fmt::format("{}'s Java virtual machine did not start: {} (line {} of its log; {}); check "
                                    "--prism-javamaxmem and the Java installation (PRISM_JAVA)",
                                    who, run.log.jvm_failure.text, run.log.jvm_failure.line, process),
                        run.log_path);
  }
  if (run.log.out_of_memory) {
    throw ExternalError(fmt::format("{} ran out of memory ({}); give Java more with "
                                    "--prism-javamaxmem (e.g. 8g)",
                                    who, process),
                        run.log_path);
  }
  if (!run.log.errors.empty()) {
    const PrismLogLine& first = run.log.errors.front();
    std::string more = run.log.errors.size() > 1
                           ? fmt::format(" (and {} more Error: lines)", run.log.errors.size() - 1)
                           : "";
    throw ExternalError(fmt::format("{} reported an error at line {} of its log: {}{}", who,
                                    first.line, first.text, more),
                        run.log_path);
  }
  if (!run.log.exceptions.empty()) {
    throw ExternalError(fmt::format("{} crashed at line {} of its log: {}", who,
                                    run.log.exceptions.front().line,
                                    run.log.exceptions.front().text),
                        run.log_path);
  }
  if (run.process.status != ProcessStatus::exited || run.process.exit_code != 0) {
    throw ExternalError(fmt::format("{} failed: {}", who, process), run.log_path);
  }
  if (run.log.program.empty() || run.log.version.empty()) {
    throw ExternalError(fmt::format("{} printed no PRISM banner (Version: line); it does not "
                                    "look like a PRISM run",
                                    who),
                        run.log_path);
  }
  return run;
}

}  // namespace tradeoff
