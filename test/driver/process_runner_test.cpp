// run_process with stand-in executables (shell scripts the test writes): exit codes, a hang past
// the timeout, a program that ignores SIGTERM, one that leaves a background child, hostile
// paths and arguments. After every run no process of the child's group may be left and no
// child of ours may be unreaped.
#include "driver/process_runner.h"

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ProcessRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tradeoff-process-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string script(const std::string& name, const std::string& body) {
    fs::path p = dir_ / name;
    std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(p, fs::perms::owner_all);
    return p.string();
  }
  ProcessSpec spec(const std::string& exe, double timeout_s = 10.0) {
    ProcessSpec s;
    s.argv = {exe};
    s.working_dir = dir_.string();
    s.log_path = (dir_ / "run.log").string();
    s.timeout_s = timeout_s;
    return s;
  }
  static bool group_gone(int pgid) { return kill(-pgid, 0) != 0 && errno == ESRCH; }
  static bool no_unreaped_children() {
    return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD;
  }
  fs::path dir_;
};

TEST_F(ProcessRunner, ReportsExitCodeAndKeepsOutputInLog) {
  auto exe = script("fail.sh", "echo to-stdout; echo to-stderr >&2; exit 3");
  ProcessResult r = run_process(spec(exe));
  EXPECT_EQ(r.status, ProcessStatus::exited);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(describe(r, 10), "exit code 3");
  EXPECT_EQ(test::slurp((dir_ / "run.log").string()), "to-stdout\nto-stderr\n");
  EXPECT_TRUE(group_gone(r.pid));
  EXPECT_TRUE(no_unreaped_children());
}

TEST_F(ProcessRunner, TimeoutKillsTheWholeGroup) {
  // The script starts a grandchild and waits: both must die.
  auto exe = script("hang.sh", "sleep 300 & sleep 300; wait");
  ProcessResult r = run_process(spec(exe, 0.3));
  EXPECT_EQ(r.status, ProcessStatus::timed_out);
  EXPECT_THAT(describe(r, 0.3), HasSubstr("timed out after 0.3 s"));
  EXPECT_TRUE(group_gone(r.pid));
  EXPECT_TRUE(no_unreaped_children());
}

TEST_F(ProcessRunner, ProgramIgnoringSigtermIsKilledAfterGrace) {
  auto exe = script("stubborn.sh", "trap '' TERM; while :; do sleep 1; done");
  ProcessSpec s = spec(exe, 0.2);
  s.kill_grace_s = 0.2;
  ProcessResult r = run_process(s);
  EXPECT_EQ(r.status, ProcessStatus::timed_out);
  EXPECT_TRUE(group_gone(r.pid));
  EXPECT_TRUE(no_unreaped_children());
}

TEST_F(ProcessRunner, BackgroundChildLeftBehindIsKilled) {
  auto exe = script("leaves.sh", "sleep 300 &\necho started");
  ProcessResult r = run_process(spec(exe));
  EXPECT_EQ(r.status, ProcessStatus::exited);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(group_gone(r.pid));
}

TEST_F(ProcessRunner, KilledBySignalIsReported) {
  auto exe = script("crash.sh", "kill -SEGV $$");
  ProcessResult r = run_process(spec(exe));
  EXPECT_EQ(r.status, ProcessStatus::signaled);
  EXPECT_EQ(r.term_signal, SIGSEGV);
  EXPECT_THAT(describe(r, 10), HasSubstr("signal 11"));
}

TEST_F(ProcessRunner, HostilePathsAndArgumentsPassVerbatim) {
  fs::path odd = dir_ / "a dir with 'quotes' \"double\"; semicolons $(x) `y`";
  fs::create_directories(odd);
  fs::path exe_path = odd / "my prism;echo pwned";
  std::ofstream(exe_path) << "#!/bin/sh\nfor a in \"$@\"; do echo \"[$a]\"; done\npwd\n";
  fs::permissions(exe_path, fs::perms::owner_all);
  ProcessSpec s = spec(exe_path.string());
  s.argv.push_back("model file.prism");
  s.argv.push_back("x; rm -rf /");
  s.argv.push_back("it's \"quoted\" $HOME");
  s.working_dir = odd.string();
  s.log_path = (odd / "log 'file'.log").string();
  ProcessResult r = run_process(s);
  ASSERT_EQ(r.status, ProcessStatus::exited) << describe(r, 10);
  EXPECT_EQ(test::slurp(s.log_path), "[model file.prism]\n[x; rm -rf /]\n[it's \"quoted\" $HOME]\n" +
                                         odd.string() + "\n");
}

TEST_F(ProcessRunner, RelativeExecutablePathIsAnchoredBeforeChdir) {
  script("rel.sh", "echo ok");
  fs::path work = dir_ / "work";
  fs::create_directories(work);
  auto previous = fs::current_path();
  fs::current_path(dir_);
  ProcessSpec s = spec("./rel.sh");
  s.working_dir = work.string();
  ProcessResult r = run_process(s);
  fs::current_path(previous);
  EXPECT_EQ(r.status, ProcessStatus::exited) << describe(r, 10);
  EXPECT_EQ(r.exit_code, 0);
}

TEST_F(ProcessRunner, EnvironmentAdditions) {
  auto exe = script("env.sh", "echo \"$TRADEOFF_TEST_VAR\"");
  ProcessSpec s = spec(exe);
  s.extra_env = {{"TRADEOFF_TEST_VAR", "a b;c"}};
  run_process(s);
  EXPECT_EQ(test::slurp(s.log_path), "a b;c\n");
}

TEST_F(ProcessRunner, MissingExecutableFailsToStart) {
  ProcessResult r = run_process(spec((dir_ / "no-such-prism").string()));
  EXPECT_EQ(r.status, ProcessStatus::failed_to_start);
  EXPECT_THAT(r.start_error, HasSubstr("could not execute"));
  EXPECT_THAT(r.start_error, HasSubstr("No such file"));
  EXPECT_TRUE(no_unreaped_children());
}

TEST_F(ProcessRunner, NonExecutableFileFailsToStart) {
  fs::path p = dir_ / "plain.txt";
  std::ofstream(p) << "not a program\n";
  ProcessResult r = run_process(spec(p.string()));
  EXPECT_EQ(r.status, ProcessStatus::failed_to_start);
  EXPECT_THAT(r.start_error, HasSubstr("Permission denied"));
}

TEST_F(ProcessRunner, MissingWorkingDirectoryFailsToStart) {
  auto exe = script("ok.sh", "exit 0");
  ProcessSpec s = spec(exe);
  s.working_dir = (dir_ / "missing").string();
  ProcessResult r = run_process(s);
  EXPECT_EQ(r.status, ProcessStatus::failed_to_start);
  EXPECT_THAT(r.start_error, HasSubstr("working directory"));
}

TEST_F(ProcessRunner, UnwritableLogIsAnExternalError) {
  auto exe = script("ok.sh", "exit 0");
  ProcessSpec s = spec(exe);
  s.log_path = (dir_ / "missing-dir" / "run.log").string();
  try {
    run_process(s);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_EQ(e.log_path(), s.log_path);
  }
}

TEST_F(ProcessRunner, KillRunningProcessesIsHarmlessWhenIdle) {
  kill_running_processes();
  SUCCEED();
}

}  // namespace
}  // namespace tradeoff
