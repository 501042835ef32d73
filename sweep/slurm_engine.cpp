#include "sweep/slurm_engine.h"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "driver/process_runner.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A word for /bin/sh: single quotes, with embedded single quotes closed and escaped.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// sbatch reads #SBATCH lines up to the first blank or command line: each must be one line.
std::string sbatch_value(const std::string& option, const std::string& value) {
  for (char c : value)
    if (c == '\n' || c == '\r') throw InputError("command line", 0, option, "expected a value on one line");
  return value;
}

}  // namespace

std::string squeue_for(const std::string& sbatch) {
  if (sbatch.find('/') == std::string::npos) return "squeue";
  return (fs::path(sbatch).parent_path() / "squeue").string();
}

std::string array_ranges(const std::vector<std::size_t>& indices) {
  std::string s;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t e = k;
    while (e + 1 < indices.size() && indices[e + 1] == indices[e] + 1) ++e;
    s += (s.empty() ? "" : ",") + (e == k ? std::to_string(indices[k]) : fmt::format("{}-{}", indices[k], indices[e]));
    k = e + 1;
  }
  return s;
}

std::string slurm_task_log(const std::string& job_id, std::size_t index) {
  return fmt::format("logs/slurm-{}_{}.log", job_id, index);
}

SlurmSubmission submit_design_array(const std::string& sweep_name, const std::vector<std::size_t>& indices,
                                    const std::string& tradeoff_exe, const std::string& out_dir,
                                    const SlurmOptions& opt) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  fs::create_directories(out / "slurm");
  fs::create_directories(out / "logs");
  SlurmSubmission sub;
  sub.indices = indices;
  sub.script = (out / "slurm" / "sweep.sbatch").string();
  std::string job_name;
  for (char c : sweep_name) job_name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  std::string script = "#!/bin/sh\n";
  script += "# Written by `tradeoff sweep` for the sweep " + job_name +
            ": one array task per design to run; the task index is the\n# design's index in plan.json. The output "
            "directory must be on a file system every node sees.\n";
  script += "#SBATCH --job-name=tradeoff-" + job_name + "\n";
  script += "#SBATCH --array=" + array_ranges(indices) + "\n";
  script += fmt::format("#SBATCH --cpus-per-task={}\n", opt.cpus_per_task);
  script += "#SBATCH --output=" + (out / "logs" / "slurm-%A_%a.log").string() + "\n";
  if (!opt.partition.empty()) script += "#SBATCH --partition=" + sbatch_value("--partition", opt.partition) + "\n";
  if (!opt.time_limit.empty()) script += "#SBATCH --time=" + sbatch_value("--time", opt.time_limit) + "\n";
  if (!opt.memory.empty()) script += "#SBATCH --mem=" + sbatch_value("--mem", opt.memory) + "\n";
  for (const std::string& e : opt.extra) script += "#SBATCH " + sbatch_value("--slurm-arg", e) + "\n";
  script += fmt::format("exec {} sweep {} --design-index \"$SLURM_ARRAY_TASK_ID\" -j {} -q{}{}\n", shell_quote(tradeoff_exe),
                        shell_quote(out.string()), opt.cpus_per_task, opt.force ? " --force" : "",
                        opt.max_memory_mb > 0 ? fmt::format(" --max-memory {}", opt.max_memory_mb) : "");
  write_file_atomically(sub.script, script);

  ProcessSpec spec;
  spec.argv = {opt.sbatch, "--parsable", sub.script};
  spec.log_path = (out / "slurm" / "sbatch.log").string();
  spec.timeout_s = opt.command_timeout_s;
  const ProcessResult r = run_process(spec);
  if (r.status == ProcessStatus::failed_to_start)
    throw ExternalError("sbatch (" + opt.sbatch + ") could not be started: " + r.start_error +
                            "; give it with --sbatch PATH or put Slurm's commands on PATH",
                        spec.log_path);
  if (r.status != ProcessStatus::exited || r.exit_code != 0)
    throw ExternalError("sbatch refused the sweep's job array: " + describe(r, spec.timeout_s), spec.log_path);
  // --parsable prints "JOBID" or "JOBID;CLUSTER" (possibly after warnings on other lines).
  std::istringstream lines(read_text(spec.log_path));
  for (std::string line; std::getline(lines, line);) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) sub.job_id = id;
  }
  if (sub.job_id.empty()) throw ExternalError("sbatch answered without a job id", spec.log_path);
  return sub;
}

void write_submission(const SlurmSubmission& s, const std::string& out_dir) {
  nlohmann::ordered_json j;
  j["job_id"] = s.job_id;
  j["script"] = s.script;
  j["indices"] = s.indices;
  write_file_atomically((fs::path(out_dir) / "slurm" / "submission.json").string(), j.dump(1) + "\n");
}

bool read_submission(const std::string& out_dir, SlurmSubmission& s) {
  std::ifstream in(fs::path(out_dir) / "slurm" / "submission.json", std::ios::binary);
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    s.job_id = j.at("job_id").get<std::string>();
    s.script = j.at("script").get<std::string>();
    s.indices = j.at("indices").get<std::vector<std::size_t>>();
    return !s.job_id.empty() && s.job_id.find_first_not_of("0123456789") == std::string::npos;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

bool slurm_job_active(const std::string& job_id, const SlurmOptions& opt, const std::string& out_dir) {
  ProcessSpec spec;
  // squeue lists pending and running tasks only; -r one line per array task.
  spec.argv = {squeue_for(opt.sbatch), "-h", "-r", "-j", job_id, "-o", "%i %T"};
  spec.log_path = (fs::path(out_dir) / "slurm" / "squeue.log").string();
  spec.timeout_s = opt.command_timeout_s;
  const ProcessResult r = run_process(spec);
  if (r.status == ProcessStatus::failed_to_start)
    throw ExternalError("squeue (" + spec.argv[0] + ") could not be started: " + r.start_error, spec.log_path);
  const std::string text = read_text(spec.log_path);
  if (r.status == ProcessStatus::exited && r.exit_code != 0 && text.find("Invalid job id") != std::string::npos)
    return false;  // finished long enough ago that Slurm has forgotten it
  if (r.status != ProcessStatus::exited || r.exit_code != 0)
    throw ExternalError("squeue failed while following Slurm job " + job_id + ": " + describe(r, spec.timeout_s),
                        spec.log_path);
  return text.find_first_not_of(" \t\r\n") != std::string::npos;
}

void wait_for_slurm_job(const std::string& job_id, const SlurmOptions& opt, const std::string& out_dir,
                        const std::function<void()>& on_poll) {
  while (slurm_job_active(job_id, opt, out_dir)) {
    on_poll();
    std::this_thread::sleep_for(std::chrono::duration<double>(opt.poll_s));
  }
  on_poll();
}

}  // namespace tradeoff::sweep
