// Atomic outputs of the built `tradeoff`: a run stopped by SIGINT or SIGTERM leaves the previous
// outputs byte for byte and no temporary file; an output directory is reused only for the same
// scenario (by OUT/scenario.hash) or with --force.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

using testing::list_tree;
using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;

const std::string kTiny = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";

std::map<std::string, std::string> contents(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const std::string& name : list_tree(dir)) files[name] = slurp(dir + "/" + name);
  return files;
}

std::string staging(const std::string& out, pid_t pid) { return out + "/.partial-" + std::to_string(pid); }

bool wait_for_file(const std::string& path, int patience_ms = 120000) {
  for (int k = 0; k < patience_ms && !std::filesystem::exists(path); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return std::filesystem::exists(path);
}

// contents(dir) without the entries below `dir/skip` (a dead process's staging folder).
std::map<std::string, std::string> contents_except(const std::string& dir, const std::string& skip) {
  std::map<std::string, std::string> files;
  for (const auto& [name, text] : contents(dir))
    if (name != skip && name.rfind(skip + "/", 0) != 0) files[name] = text;
  return files;
}

// Starts `tradeoff args...` with stdout and stderr to /dev/null; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<std::string> copy = args;
    std::string bin = TRADEOFF_BINARY;
    std::vector<char*> argv{bin.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for `pid`; a child still alive after `patience` polls is killed (a hang guard, so a
// broken signal handler fails the test instead of blocking it), and reported as -1.
int wait_exit(pid_t pid, int patience_polls = 6000) {
  int status = 0;
  for (int k = 0; k < patience_polls; ++k) {
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

class Interrupted : public ::testing::TestWithParam<int> {};

TEST_P(Interrupted, LeavesThePreviousOutputsAndNoTemporaries) {
  const int sig = GetParam();
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "200", "-q"}, scratch.path()).exit_code, 0);
  const auto before = contents(out);
  ASSERT_TRUE(before.count("mdp.json"));

  // A long build into the same directory: interrupted once it has stamped its staging folder,
  // that is while it simulates particles, before it writes mdp.json.
  const pid_t pid = spawn({"abstract", kTiny, "-o", out, "-N", "400000", "-j", "1"});
  ASSERT_TRUE(wait_for_file(staging(out, pid) + "/scenario.hash")) << "the run never started";
  ASSERT_EQ(::kill(pid, sig), 0);
  EXPECT_EQ(wait_exit(pid), 128 + sig) << "expected the run to die of the signal";

  EXPECT_EQ(contents(out), before) << "previous outputs changed or temporaries left";
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// `run` writes for minutes (models, front, schedules, then validation, figures, report): stopped
// after it has written the front into its staging folder, during the validation, the output
// directory is still exactly the previous run's, and the staging folder is gone.
class InterruptedRun : public ::testing::TestWithParam<int> {};

TEST_P(InterruptedRun, LeavesThePreviousRunWhole) {
  const int sig = GetParam();
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures"}, scratch.path())
                .exit_code,
            0);
  const auto before = contents(out);
  ASSERT_TRUE(before.count("report.md") && before.count("validation.json"));
  for (const auto& [name, text] : before) EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;

  // Other particle and run counts: every file of the new run would differ from the previous.
  const pid_t pid = spawn({"run", kTiny, "-o", out, "-N", "300", "-R", "5000000", "-j", "1", "--no-figures"});
  const std::string staged_front = out + "/.partial-" + std::to_string(pid) + "/pareto.json";
  for (int k = 0; k < 120000 && !std::filesystem::exists(staged_front); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(std::filesystem::exists(staged_front)) << "the run never reached its validation";
  ASSERT_EQ(::kill(pid, sig), 0);
  EXPECT_EQ(wait_exit(pid), 128 + sig) << "expected the run to die of the signal";

  EXPECT_EQ(contents(out), before) << "previous outputs changed, or a temporary or staging folder left";
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptedRun, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

TEST(OutputDirectory, ReusedForTheSameScenarioOnly) {
  ScratchDir scratch;
  const std::string out = scratch / "out", other = scratch / "other.yaml";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch.path()).exit_code, 0);
  const auto first = contents(out);

  // The same scenario again: allowed without --force.
  EXPECT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch.path()).exit_code, 0);
  EXPECT_EQ(contents(out), first);

  // Another scenario (another name, so another hash): refused, nothing touched.
  {
    std::string text = slurp(kTiny);
    text.replace(text.find("name: tiny"), 10, "name: other");
    std::ofstream(other) << text;
  }
  const testing::CliResult refused =
      run_cli({"abstract", other, "-o", out, "-N", "100", "-q"}, scratch.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(out), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("another scenario"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(contents(out), first);

  // With --force: rewritten, stamped with the new hash.
  EXPECT_EQ(run_cli({"abstract", other, "-o", out, "-N", "100", "-q", "--force"}, scratch.path()).exit_code, 0);
  EXPECT_NE(slurp(out + "/scenario.hash"), first.at("scenario.hash"));
  for (const std::string& name : list_tree(out))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

// The same scenario edited (its name kept) reuses its OUT without --force, as a Makefile that
// depends on the scenario file needs, and the new MDP replaces every output derived from the old
// one: no front, schedule, validation or report is left beside it. A file the tool did not
// write stays.
TEST(OutputDirectory, AnEditedScenarioReplacesEverythingDerivedFromTheOldMdp) {
  ScratchDir scratch;
  const std::string out = scratch / "out", edited = scratch / "tiny.yaml";
  ASSERT_EQ(run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures", "--held-out"},
                    scratch.path())
                .exit_code,
            0);
  ASSERT_EQ(run_cli({"schedule", out, "--vertex", "1"}, scratch.path()).exit_code, 0);
  ASSERT_EQ(run_cli({"simulate", out, "--schedule", out + "/schedule.csv", "-R", "10", "-q"}, scratch.path()).exit_code,
            0);
  std::ofstream(out + "/notes.txt") << "mine\n";
  for (const char* f : {"pareto.json", "schedule.csv", "schedules", "validation.json", "trajectories", "report.md",
                        "mdp-held-out.json", "simulate", "design_points.csv"})
    ASSERT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  {
    std::string text = slurp(kTiny);
    text.replace(text.find("sigma_w: 0.01"), 13, "sigma_w: 0.02");
    std::ofstream(edited) << text;
  }
  const auto r = run_cli({"abstract", edited, "-o", out, "-N", "100", "-q"}, scratch.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"pareto.json", "pareto.csv", "schedule.csv", "schedules", "validation.json", "validation.csv",
                        "trajectories", "report.md", "mdp-held-out.json", "simulate", "design_points.csv"})
    EXPECT_FALSE(std::filesystem::exists(out + "/" + f)) << f << " was left beside the new MDP";
  for (const char* f : {"mdp.json", "model.prism", "scenario.yaml", "scenario.hash", "notes.txt"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_EQ(slurp(out + "/scenario.yaml"), slurp(edited));
  // simulate finds the scenario abstract copied in.
  ASSERT_EQ(run_cli({"schedule", out, "--sigma", "off"}, scratch.path()).exit_code, 0);
  const auto s = run_cli({"simulate", out, "--schedule", out + "/schedule.csv", "-R", "10", "-q"}, scratch.path());
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/validation.json"));
}

// A commit cut short after its files were staged (SIGKILL while moving in) still removes what
// the new output set replaces, when the next command finishes moving it in.
TEST(OutputDirectory, ACutShortReplacementIsFinishedByTheNextCommand) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  std::filesystem::create_directories(out + "/.partial-999999");
  std::ofstream(out + "/pareto.json") << "old front\n";
  std::ofstream(out + "/mdp.json.old") << "x\n";
  std::ofstream(out + "/.partial-999999/mdp.json") << "new\n";
  std::ofstream(out + "/.partial-999999/.replaces") << "pareto.json\nmdp.json\n";
  std::ofstream(out + "/.partial-999999/.complete");
  const auto r = run_cli({"pareto", out, "-q"}, scratch.path());  // locks OUT first
  (void)r;  // it fails on the made-up mdp.json; what matters is what it moved in first
  EXPECT_EQ(slurp(out + "/mdp.json"), "new\n");
  EXPECT_FALSE(std::filesystem::exists(out + "/pareto.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/mdp.json.old"));
  EXPECT_FALSE(std::filesystem::exists(out + "/.partial-999999"));
}

// SIGKILL runs no handler: the staging folder of the killed `run` stays, but OUT's files are the
// previous run's, and the next command writing OUT removes the dead process's staging folder.
TEST(KilledRun, LeavesThePreviousRunAndTheNextRunRemovesItsStagingFolder) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures"}, scratch.path())
                .exit_code,
            0);
  const auto before = contents(out);

  const pid_t pid = spawn({"run", kTiny, "-o", out, "-N", "300", "-R", "5000000", "-j", "1", "--no-figures"});
  ASSERT_TRUE(wait_for_file(staging(out, pid) + "/pareto.json")) << "the run never reached its validation";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  const std::string left = ".partial-" + std::to_string(pid);
  ASSERT_TRUE(std::filesystem::exists(out + "/" + left)) << "expected the killed run's staging folder";
  EXPECT_EQ(contents_except(out, left), before) << "previous outputs changed";

  // The next run (same options as the first: the same files) removes it.
  const auto again = run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures"}, scratch.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(contents(out), before) << "a staging folder or temporary left, or the outputs differ";
}

// An abstraction of another scenario (--force) killed mid-build: on main it had already stamped
// OUT with the new scenario's hash; now nothing of it reaches OUT.
TEST(KilledAbstract, LeavesThePreviousOutputsWhole) {
  ScratchDir scratch;
  const std::string out = scratch / "out", other = scratch / "other.yaml";
  {
    std::ofstream(other) << slurp(kTiny) << "# another design\n";
  }
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "200", "-q"}, scratch.path()).exit_code, 0);
  const auto before = contents(out);
  const pid_t pid = spawn({"abstract", other, "-o", out, "-N", "400000", "-j", "1", "--force"});
  ASSERT_TRUE(wait_for_file(staging(out, pid) + "/scenario.hash")) << "the run never started";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  EXPECT_EQ(contents_except(out, ".partial-" + std::to_string(pid)), before);
}

// Two processes writing one directory: the second is refused (exit 6) before it touches
// anything, and the first completes undisturbed.
TEST(ConcurrentWriters, TheSecondIsRefusedAndTheFirstCompletes) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  const pid_t first = spawn({"abstract", kTiny, "-o", out, "-N", "8000", "-j", "1"});
  ASSERT_TRUE(wait_for_file(staging(out, first) + "/scenario.hash")) << "the first never started";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"abstract", kTiny, "-o", out, "-N", "100", "-q"},
        std::vector<std::string>{"run", kTiny, "-o", out, "-N", "100", "-R", "5", "-q", "--no-figures"},
        std::vector<std::string>{"export", kTiny, "-o", out, "-N", "100", "-q"}}) {
    const auto second = run_cli(args, scratch.path());
    EXPECT_EQ(second.exit_code, 6) << args[0] << ": " << second.err;
    EXPECT_NE(second.err.find(out), std::string::npos) << second.err;
    EXPECT_NE(second.err.find("another tradeoff process"), std::string::npos) << second.err;
    EXPECT_NE(second.err.find(".partial-" + std::to_string(first)), std::string::npos) << second.err;
  }
  // The first abstraction takes a minute or more under the sanitizers on a loaded machine.
  EXPECT_EQ(wait_exit(first, 50000), 0);
  // Exactly the first one's outputs: its particle count, no staging folder of the second.
  EXPECT_NE(slurp(out + "/mdp.json").find("\"particles\": 8000"), std::string::npos);
  for (const std::string& name : list_tree(out)) {
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
  }
}

// With --wait-lock (or TRADEOFF_WAIT_LOCK) the second waits for the first and then does its own
// work, as `make -j2` needs when two targets write one OUT; --wait-lock-timeout gives up, exit 6.
TEST(ConcurrentWriters, TheSecondWaitsForTheFirstWhenAsked) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch.path()).exit_code, 0);
  const pid_t holder = spawn({"abstract", kTiny, "-o", out, "-N", "8000", "-j", "1"});
  ASSERT_TRUE(wait_for_file(staging(out, holder) + "/scenario.hash")) << "the holder never started";
  const auto gave_up = run_cli({"pareto", out, "-q", "--wait-lock-timeout", "0.3"}, scratch.path());
  EXPECT_EQ(gave_up.exit_code, 6) << gave_up.err;
  EXPECT_NE(gave_up.err.find("waited"), std::string::npos) << gave_up.err;
  const auto waited = run_cli({"pareto", out, "-q", "--wait-lock"}, scratch.path());
  EXPECT_EQ(waited.exit_code, 0) << waited.err;
  // It ran after the holder had committed: its front is of the holder's 8000-particle MDP.
  EXPECT_EQ(wait_exit(holder, 50000), 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/pareto.json"));
  EXPECT_NE(slurp(out + "/mdp.json").find("\"particles\": 8000"), std::string::npos);
  EXPECT_LT(std::filesystem::last_write_time(out + "/mdp.json"), std::filesystem::last_write_time(out + "/pareto.json"));
  // The environment variable does the same.
  const pid_t again = spawn({"abstract", kTiny, "-o", out, "-N", "8000", "-j", "1", "-q"});
  ASSERT_TRUE(wait_for_file(staging(out, again) + "/scenario.hash"));
  ::setenv("TRADEOFF_WAIT_LOCK", "forever", 1);
  const auto env = run_cli({"pareto", out, "-q"}, scratch.path());
  ::unsetenv("TRADEOFF_WAIT_LOCK");
  EXPECT_EQ(env.exit_code, 0) << env.err;
  EXPECT_EQ(wait_exit(again, 50000), 0);
}

// `pareto`, `simulate`, `export` and `schedule` add files to an OUT that holds a run: they are staged and
// locked like `run` (here: refused while another process holds OUT), and a temporary left by a
// dead process is removed by the next command that writes OUT.
TEST(AddingCommands, AreLockedAndRemoveDeadProcessesTemporaries) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures"}, scratch.path())
                .exit_code,
            0);
  // A dead process's pid: a child that has exited and been reaped.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stale = out + "/pareto.json.tmp." + std::to_string(dead);
  std::ofstream(stale) << "half a file";
  const std::string live = out + "/pareto.json.tmp." + std::to_string(::getpid());  // this test: alive
  std::ofstream(live) << "still being written";
  const auto pareto = run_cli({"pareto", out}, scratch.path());
  EXPECT_EQ(pareto.exit_code, 0) << pareto.err;
  EXPECT_FALSE(std::filesystem::exists(stale)) << "a dead process's temporary survived";
  EXPECT_TRUE(std::filesystem::exists(live)) << "a live process's temporary was removed";
  std::filesystem::remove(live);

  const pid_t holder = spawn({"abstract", kTiny, "-o", out, "-N", "400000", "-j", "1"});
  ASSERT_TRUE(wait_for_file(staging(out, holder) + "/scenario.hash"));
  const auto before = contents_except(out, ".partial-" + std::to_string(holder));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"pareto", out},
        std::vector<std::string>{"simulate", out, "--schedule", out + "/schedules/sigma_off.csv", "-R", "5", "-q"},
        std::vector<std::string>{"export", out, "-o", out},
        std::vector<std::string>{"schedule", out, "--sigma", "off"},
        std::vector<std::string>{"schedule", out, "--sigma", "on", "-o", scratch / "elsewhere.csv"}}) {
    const auto r = run_cli(args, scratch.path());
    EXPECT_EQ(r.exit_code, 6) << args[0] << ": " << r.err;
  }
  EXPECT_EQ(contents_except(out, ".partial-" + std::to_string(holder)), before);
  EXPECT_FALSE(std::filesystem::exists(scratch / "elsewhere.csv"));
  ::kill(holder, SIGTERM);
  wait_exit(holder);
  // Unlocked again, `schedule` stages OUT/schedule.csv and moves it in.
  const auto schedule = run_cli({"schedule", out, "--sigma", "off"}, scratch.path());
  EXPECT_EQ(schedule.exit_code, 0) << schedule.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/schedule.csv"));
  for (const std::string& name : list_tree(out)) EXPECT_EQ(name.rfind(".partial-", 0), std::string::npos) << name;
}

}  // namespace
}  // namespace tradeoff
