#include "sweep/slurm_engine.h"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/atomic_file.h"
#include "common/file_bytes.h"
#include "common/input_error.h"
#include "driver/process_runner.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;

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

std::string slurm_task_log(const std::string& job_id, std::size_t task) {
  return fmt::format("logs/slurm-{}_{}.log", job_id, task);
}

std::string SlurmSubmission::job_ids() const {
  std::string s;
  for (const SlurmArray& a : arrays) s += (s.empty() ? "" : ",") + a.job_id;
  return s;
}

bool SlurmSubmission::task_of(std::size_t index, std::string& job_id, std::size_t& task) const {
  for (const SlurmArray& a : arrays)
    for (std::size_t k = 0; k < a.indices.size(); ++k)
      if (a.indices[k] == index) {
        job_id = a.job_id;
        task = k;
        return true;
      }
  return false;
}

std::size_t SlurmSubmission::tasks() const {
  std::size_t n = 0;
  for (const SlurmArray& a : arrays) n += a.indices.size();
  return n;
}

namespace {

SlurmArray submit_array(const std::string& job_name, std::size_t number, const std::vector<std::size_t>& indices,
                        const std::string& tradeoff_exe, const fs::path& out, const SlurmOptions& opt) {
  SlurmArray a;
  a.indices = indices;
  a.script = (out / "slurm" / fmt::format("sweep-{}.sbatch", number)).string();
  a.task_list = (out / "slurm" / fmt::format("tasks-{}.txt", number)).string();
  std::string tasks;
  for (std::size_t i : indices) tasks += std::to_string(i) + "\n";
  write_file_atomically(a.task_list, tasks);
  std::string script = "#!/bin/sh\n";
  script += "# Written by `tradeoff sweep` for the sweep " + job_name +
            ": task K of this array runs the design whose index in plan.json is\n# line K + 1 of " +
            fs::path(a.task_list).filename().string() + ". The output directory must be on a file system every node sees.\n";
  script += "#SBATCH --job-name=tradeoff-" + job_name + "\n";
  script += fmt::format("#SBATCH --array=0-{}\n", indices.size() - 1);
  script += fmt::format("#SBATCH --cpus-per-task={}\n", opt.cpus_per_task);
  script += "#SBATCH --output=" + (out / "logs" / "slurm-%A_%a.log").string() + "\n";
  if (!opt.partition.empty()) script += "#SBATCH --partition=" + sbatch_value("--partition", opt.partition) + "\n";
  if (!opt.time_limit.empty()) script += "#SBATCH --time=" + sbatch_value("--time", opt.time_limit) + "\n";
  if (!opt.memory.empty()) script += "#SBATCH --mem=" + sbatch_value("--mem", opt.memory) + "\n";
  for (const std::string& e : opt.extra) script += "#SBATCH " + sbatch_value("--slurm-arg", e) + "\n";
  script += "design=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shell_quote(a.task_list) + ")\n";
  script += fmt::format("exec {} sweep {} --design-index \"$design\" -j {} -q{}{}\n", shell_quote(tradeoff_exe),
                        shell_quote(out.string()), opt.cpus_per_task, opt.force ? " --force" : "",
                        opt.max_memory_mb > 0 ? fmt::format(" --max-memory {}", opt.max_memory_mb) : "");
  write_file_atomically(a.script, script);

  ProcessSpec spec;
  spec.argv = {opt.sbatch, "--parsable", a.script};
  spec.log_path = (out / "slurm" / "sbatch.log").string();
  spec.timeout_s = opt.command_timeout_s;
  const ProcessResult r = run_process(spec);
  if (r.status == ProcessStatus::failed_to_start)
    throw ExternalError("sbatch (" + opt.sbatch + ") could not be started: " + r.start_error +
                            "; give it with --sbatch PATH or put Slurm's commands on PATH",
                        spec.log_path);
  if (r.status != ProcessStatus::exited || r.exit_code != 0)
    throw ExternalError("sbatch refused the sweep's job array " + a.script + ": " + describe(r, spec.timeout_s),
                        spec.log_path);
  // --parsable prints "JOBID" or "JOBID;CLUSTER" (possibly after warnings on other lines).
  std::istringstream lines(read_file_bytes(spec.log_path));
  for (std::string line; std::getline(lines, line);) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) a.job_id = id;
  }
  if (a.job_id.empty()) throw ExternalError("sbatch answered without a job id", spec.log_path);
  return a;
}

}  // namespace

SlurmSubmission submit_design_arrays(const std::string& sweep_name, const std::vector<std::size_t>& indices,
                                     const std::string& tradeoff_exe, const std::string& out_dir,
                                     const SlurmOptions& opt) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  fs::create_directories(out / "slurm");
  fs::create_directories(out / "logs");
  std::string job_name;
  for (char c : sweep_name) job_name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  SlurmSubmission sub;
  const std::size_t size = std::max<std::size_t>(1, opt.array_size);
  for (std::size_t first = 0; first < indices.size(); first += size) {
    const std::vector<std::size_t> chunk(indices.begin() + static_cast<std::ptrdiff_t>(first),
                                         indices.begin() + static_cast<std::ptrdiff_t>(std::min(indices.size(), first + size)));
    sub.arrays.push_back(submit_array(job_name, sub.arrays.size() + 1, chunk, tradeoff_exe, out, opt));
    write_submission(sub, out.string());
  }
  return sub;
}

void write_submission(const SlurmSubmission& s, const std::string& out_dir) {
  nlohmann::ordered_json j;
  j["format"] = "tradeoff-sweep-slurm";
  j["version"] = 2;
  auto& arrays = j["arrays"] = nlohmann::ordered_json::array();
  for (const SlurmArray& a : s.arrays)
    arrays.push_back({{"job_id", a.job_id}, {"script", a.script}, {"task_list", a.task_list}, {"indices", a.indices}});
  write_file_atomically((fs::path(out_dir) / "slurm" / "submission.json").string(), j.dump(1) + "\n");
}

bool read_submission(const std::string& out_dir, SlurmSubmission& s) {
  std::ifstream in(fs::path(out_dir) / "slurm" / "submission.json", std::ios::binary);
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != "tradeoff-sweep-slurm" || j.at("version") != 2) return false;
    s.arrays.clear();
    for (const auto& a : j.at("arrays")) {
      SlurmArray arr;
      arr.job_id = a.at("job_id").get<std::string>();
      arr.script = a.at("script").get<std::string>();
      arr.task_list = a.at("task_list").get<std::string>();
      arr.indices = a.at("indices").get<std::vector<std::size_t>>();
      if (arr.job_id.empty() || arr.job_id.find_first_not_of("0123456789") != std::string::npos) return false;
      s.arrays.push_back(std::move(arr));
    }
    return !s.arrays.empty();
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
  const std::string text = read_file_bytes(spec.log_path);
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
