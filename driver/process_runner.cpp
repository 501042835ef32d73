// fork/exec with a process group per run. Everything the child needs (argument and environment
// arrays, the log descriptor) is prepared before fork, so the child only calls async-signal-safe
// functions. Exec failures travel back through a close-on-exec pipe.
#include "driver/process_runner.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "common/input_error.h"

extern char** environ;

namespace tradeoff {
namespace {

// Process groups of the runs in progress, for kill_running_processes(). 0 = free slot.
std::array<std::atomic<pid_t>, 64> running_groups{};

struct GroupSlot {
  explicit GroupSlot(pid_t pgid) {
    for (auto& slot : running_groups) {
      pid_t expected = 0;
      if (slot.compare_exchange_strong(expected, pgid)) {
        slot_ = &slot;
        return;
      }
    }
  }
  ~GroupSlot() {
    if (slot_ != nullptr) slot_->store(0);
  }
  std::atomic<pid_t>* slot_ = nullptr;
};

std::vector<std::string> build_environment(
    const std::vector<std::pair<std::string, std::string>>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    std::string entry(*e);
    bool replaced = false;
    for (const auto& [name, value] : extra) {
      if (entry.compare(0, name.size() + 1, name + "=") == 0) replaced = true;
    }
    if (!replaced) env.push_back(std::move(entry));
  }
  for (const auto& [name, value] : extra) env.push_back(name + "=" + value);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> result;
  result.reserve(strings.size() + 1);
  for (auto& s : strings) result.push_back(s.data());
  result.push_back(nullptr);
  return result;
}

// Child side: only async-signal-safe calls. Writes errno and a stage code to `report_fd` on
// failure and exits with 127.
[[noreturn]] void exec_child(int log_fd, int report_fd, const char* working_dir, char** argv,
                             char** envp, pid_t parent) {
  int stage = 0;
  auto fail = [&](int which) {
    int payload[2] = {which, errno};
    ssize_t ignored = write(report_fd, payload, sizeof payload);
    (void)ignored;
    _exit(127);
  };
  if (setpgid(0, 0) != 0) fail(stage = 1);
  // Die with the thread that started us, unless it is already gone.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  // Default signal handling for the program (the parent may ignore some).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD, SIGHUP, SIGQUIT}) sigaction(sig, &dfl, nullptr);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd < 0 || dup2(null_fd, STDIN_FILENO) < 0) fail(stage = 2);
  if (dup2(log_fd, STDOUT_FILENO) < 0 || dup2(log_fd, STDERR_FILENO) < 0) fail(stage = 3);
  if (working_dir != nullptr && chdir(working_dir) != 0) fail(stage = 4);
  // A bare name is searched in PATH (execvpe keeps our environment); a path is used as is.
  if (std::strchr(argv[0], '/') == nullptr) {
    execvpe(argv[0], argv, envp);
  } else {
    execve(argv[0], argv, envp);
  }
  fail(stage = 5);
  _exit(127);
}

const char* stage_name(int stage) {
  switch (stage) {
    case 1: return "setpgid";
    case 2: return "redirect stdin";
    case 3: return "redirect output to the log";
    case 4: return "change to the working directory";
    default: return "execute";
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Waits (without reaping) until `pid` has exited or `deadline_s` has passed. True if exited.
bool wait_exit_unreaped(pid_t pid, std::chrono::steady_clock::time_point start, double deadline_s) {
  auto sleep = std::chrono::microseconds(500);
  for (;;) {
    siginfo_t info{};
    int rc = waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
    if (rc == 0 && info.si_pid == pid) return true;
    if (rc != 0 && errno != EINTR) return true;  // no such child: treat as gone
    if (deadline_s > 0 && seconds_since(start) >= deadline_s) return false;
    std::this_thread::sleep_for(sleep);
    sleep = std::min(sleep * 2, std::chrono::microseconds(20000));
  }
}

}  // namespace

ProcessResult run_process(const ProcessSpec& spec) {
  // Orphans of our children are re-parented to this process instead of to init, so the
  // clean-up below can reap them (init does not always do it promptly, e.g. in containers).
  static const bool subreaper = prctl(PR_SET_CHILD_SUBREAPER, 1) == 0;
  (void)subreaper;
  ProcessResult result;
  if (spec.argv.empty()) {
    result.start_error = "empty argument vector";
    return result;
  }
  int log_fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    throw ExternalError(fmt::format("cannot create the log file: {}", std::strerror(errno)),
                        spec.log_path);
  }
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    close(log_fd);
    result.start_error = fmt::format("pipe: {}", std::strerror(errno));
    return result;
  }
  std::vector<std::string> args = spec.argv;
  // A relative path would be resolved after the chdir: anchor it to our directory now.
  if (args[0].find('/') != std::string::npos && args[0][0] != '/') {
    args[0] = (std::filesystem::current_path() / args[0]).string();
  }
  std::vector<std::string> env = build_environment(spec.extra_env);
  std::vector<char*> argv = pointers(args);
  std::vector<char*> envp = pointers(env);
  const char* working_dir = spec.working_dir.empty() ? nullptr : spec.working_dir.c_str();
  pid_t parent = getpid();

  auto start = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(log_fd);
    close(report[0]);
    close(report[1]);
    result.start_error = fmt::format("fork: {}", std::strerror(err));
    return result;
  }
  if (pid == 0) exec_child(log_fd, report[1], working_dir, argv.data(), envp.data(), parent);

  // Parent. Set the group from this side too, so kill(-pid) works before the child runs.
  setpgid(pid, pid);
  GroupSlot slot(pid);
  close(log_fd);
  close(report[1]);
  int payload[2] = {0, 0};
  ssize_t got;
  do {
    got = read(report[0], payload, sizeof payload);
  } while (got < 0 && errno == EINTR);
  close(report[0]);

  bool exited = true;
  if (got == static_cast<ssize_t>(sizeof payload)) {
    result.start_error = fmt::format("could not {} '{}': {}", stage_name(payload[0]),
                                     payload[0] == 4 ? spec.working_dir : spec.argv[0],
                                     std::strerror(payload[1]));
  } else {
    exited = wait_exit_unreaped(pid, start, spec.timeout_s);
    if (!exited) {
      kill(-pid, SIGTERM);
      wait_exit_unreaped(pid, std::chrono::steady_clock::now(), spec.kill_grace_s);
    }
  }
  // The child is a zombie (or about to be): its pid, hence the group id, cannot be reused yet,
  // so killing the group here reaches only what it left behind.
  kill(-pid, SIGKILL);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  // Members of the group orphaned by the child were re-parented to us (we are a subreaper):
  // reap them so they do not linger as zombies.
  int ignored = 0;
  while (waitpid(-pid, &ignored, 0) > 0 || errno == EINTR) {
  }
  result.elapsed_s = seconds_since(start);
  result.pid = pid;
  if (!result.start_error.empty()) {
    result.status = ProcessStatus::failed_to_start;
  } else if (!exited) {
    result.status = ProcessStatus::timed_out;
  } else if (WIFEXITED(wstatus)) {
    result.status = ProcessStatus::exited;
    result.exit_code = WEXITSTATUS(wstatus);
  } else if (WIFSIGNALED(wstatus)) {
    result.status = ProcessStatus::signaled;
    result.term_signal = WTERMSIG(wstatus);
  }
  return result;
}

std::string describe(const ProcessResult& result, double timeout_s) {
  switch (result.status) {
    case ProcessStatus::exited:
      return fmt::format("exit code {}", result.exit_code);
    case ProcessStatus::signaled:
      return fmt::format("killed by signal {} ({})", result.term_signal,
                         strsignal(result.term_signal));
    case ProcessStatus::timed_out:
      return fmt::format("timed out after {:g} s (--prism-timeout); the process group was killed",
                         timeout_s);
    case ProcessStatus::failed_to_start:
      return result.start_error;
  }
  return "unknown status";
}

void kill_running_processes() noexcept {
  for (auto& slot : running_groups) {
    pid_t pgid = slot.load();
    if (pgid > 0) kill(-pgid, SIGKILL);
  }
}

}  // namespace tradeoff
