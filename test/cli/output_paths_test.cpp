// No command writes over a file it reads, or over a file of an output directory that another
// command reads: each command given such a path is refused (exit 2, both roles named) and every
// file stays byte for byte as it was. Paths are compared by inode and after resolving symlinks
// and "..", so a hard link, a symlinked directory or a roundabout path is caught too.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;

const std::string kTiny = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";

// Every file below `dir` with its bytes.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return files;
}

void copy_file(const std::string& from, const std::string& to) {
  fs::create_directories(fs::path(to).parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

class OutputPaths : public ::testing::Test {
 protected:
  // One small `run` (its OUT holds every file the commands read) shared by the tests.
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir;
    out_ = *scratch_ / "out";
    const CliResult r = run_cli({"run", kTiny, "-o", out_, "-N", "300", "-R", "50", "--no-figures", "-q"}, scratch_->path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    other_ = *scratch_ / "other";  // another design's OUT: the same scenario at another seed
    const CliResult o = run_cli({"abstract", kTiny, "-o", other_, "-N", "300", "--seed", "7", "-q"}, scratch_->path());
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }

  // Runs `args`, expects the refusal naming `option` and every text of `expected`, and checks
  // that neither OUT nor the other OUT changed.
  static void expect_refused(const std::vector<std::string>& args, const std::vector<std::string>& expected) {
    const auto before = snapshot(out_), before_other = snapshot(other_);
    const CliResult r = run_cli(args, scratch_->path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    for (const std::string& text : expected) EXPECT_NE(r.err.find(text), std::string::npos) << text << "\n" << r.err;
    EXPECT_TRUE(snapshot(out_) == before) << "OUT changed: " << r.err;
    EXPECT_TRUE(snapshot(other_) == before_other) << "the other OUT changed: " << r.err;
  }

  static ScratchDir* scratch_;
  static std::string out_, other_;
};
ScratchDir* OutputPaths::scratch_ = nullptr;
std::string OutputPaths::out_, OutputPaths::other_;

TEST_F(OutputPaths, ScheduleRefusesToWriteOverTheMdpItReads) {
  expect_refused({"schedule", out_, "--vertex", "1", "-o", out_ + "/mdp.json"},
                 {"'-o'", "/mdp.json would write the schedule over the MDP this command reads"});
  // The same file reached through "..", a symlinked directory and a hard link.
  expect_refused({"schedule", out_, "--vertex", "1", "-o", out_ + "/../out/./pareto.json"},
                 {"the schedule over the Pareto front this command reads"});
  const std::string link = *scratch_ / "link-to-out";
  fs::create_directory_symlink(out_, link);
  expect_refused({"schedule", out_, "--vertex", "1", "-o", link + "/mdp.json"}, {"the MDP this command reads"});
  const std::string hard = *scratch_ / "hard-link.json";
  fs::create_hard_link(out_ + "/mdp.json", hard);
  expect_refused({"schedule", out_, "--vertex", "1", "-o", hard}, {"the MDP this command reads"});
  EXPECT_EQ(slurp(hard), slurp(out_ + "/mdp.json"));
  fs::remove(hard);
  fs::remove(link);
}

TEST_F(OutputPaths, ScheduleRefusesTheFilesOtherCommandsReadFromAnOutputDirectory) {
  expect_refused({"schedule", out_, "--vertex", "1", "-o", out_ + "/scenario.yaml"},
                 {"the schedule over the scenario of that output directory, which simulate reads"});
  expect_refused({"schedule", out_, "--vertex", "1", "-o", out_ + "/schedules/matched.csv"},
                 {"over a schedule `run` validated"});
  expect_refused({"schedule", out_, "--vertex", "1", "-o", other_ + "/mdp.json"},
                 {"the MDP of that output directory, which pareto, schedule"});
  // A free path is written, and so is the default OUT/schedule.csv.
  const CliResult ok = run_cli({"schedule", out_, "--vertex", "1", "-o", *scratch_ / "mine.csv"}, scratch_->path());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(slurp(*scratch_ / "mine.csv").find("i,j,on,off,sbo,end"), std::string::npos);
}

TEST_F(OutputPaths, AbstractAndRunRefuseAScenarioTheyWouldOverwrite) {
  // A scenario kept under a name the command writes (YAML in a file called mdp.json).
  const std::string dir = *scratch_ / "s1";
  copy_file(kTiny, dir + "/mdp.json");
  const std::string before = slurp(dir + "/mdp.json");
  const CliResult a = run_cli({"abstract", dir + "/mdp.json", "-o", dir, "-N", "200", "-q"}, scratch_->path());
  EXPECT_EQ(a.exit_code, 2) << a.err;
  EXPECT_NE(a.err.find("would write mdp.json (an output of this command) over the scenario this command reads"),
            std::string::npos)
      << a.err;
  EXPECT_EQ(slurp(dir + "/mdp.json"), before);
  copy_file(kTiny, dir + "/report.md");
  const CliResult r = run_cli({"run", dir + "/report.md", "-o", dir, "-N", "200", "-R", "20", "--no-figures", "-q"},
                              scratch_->path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("report.md (an output of this command) over the scenario this command reads"), std::string::npos)
      << r.err;
  // -o naming the scenario file itself.
  const CliResult s = run_cli({"abstract", dir + "/report.md", "-o", dir + "/report.md", "-q"}, scratch_->path());
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_NE(s.err.find("would write an output directory over the scenario this command reads"), std::string::npos)
      << s.err;
  EXPECT_EQ(slurp(dir + "/report.md"), before);
}

TEST_F(OutputPaths, RunFromItsOwnCopyOfTheScenarioIsAllowed) {
  // OUT/scenario.yaml is the scenario's bytes: rerunning from it writes the same bytes back.
  const std::string dir = *scratch_ / "rerun";
  fs::create_directories(dir);
  copy_file(kTiny, dir + "/scenario.yaml");
  const std::string bytes = slurp(dir + "/scenario.yaml");
  const CliResult r = run_cli({"run", dir + "/scenario.yaml", "-o", dir, "-N", "200", "-R", "20", "--no-figures", "-q"},
                              scratch_->path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir + "/scenario.yaml"), bytes);
}

TEST_F(OutputPaths, ExportAndParetoRefuseTheirInputsAndAnotherMdpsDirectory) {
  expect_refused({"export", out_ + "/model.tra", "-o", out_},
                 {"would write model.tra (an output of this command) over the explicit model this command reads"});
  expect_refused({"export", out_, "-o", other_}, {"holds another MDP", "its models"});
  expect_refused({"pareto", out_, "-o", other_}, {"holds another MDP", "its Pareto front (pareto.json)"});
  expect_refused({"pareto", out_ + "/mdp.json", "-o", other_}, {"holds another MDP"});
}

TEST_F(OutputPaths, SimulateRefusesAScheduleItWouldOverwrite) {
  const std::string dir = *scratch_ / "sim";
  fs::remove_all(dir);
  fs::copy(out_, dir, fs::copy_options::recursive);
  copy_file(out_ + "/schedules/matched.csv", dir + "/validation.csv");
  const std::string before = slurp(dir + "/validation.csv");
  // Into OUT itself (-o OUT: without it, a run's OUT gets the results in OUT/simulate/).
  const CliResult r =
      run_cli({"simulate", dir, "--schedule", dir + "/validation.csv", "-R", "20", "-q", "-o", dir}, scratch_->path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("validation.csv (an output of this command) over a schedule this command reads (--schedule)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(dir + "/validation.csv"), before);
}

TEST_F(OutputPaths, CompareAndSweepRefuseAnOutputOverTheirInputs) {
  expect_refused({"compare", out_, other_, "-o", out_ + "/mdp.json", "--no-figures"},
                 {"would write an output directory over an MDP this command reads"});
  const std::string sweep = *scratch_ / "sweep.yaml";
  std::ofstream(sweep) << "name: s\nbase: " << kTiny << "\naxes:\n  localization_module.on_power_w: [4, 8]\n"
                       << "run: {runs: 20, figures: false}\n";
  const std::string bytes = slurp(sweep);
  const CliResult r = run_cli({"sweep", sweep, "-o", sweep, "-q"}, scratch_->path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("over the sweep file this command reads"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(sweep), bytes);
}

}  // namespace
}  // namespace tradeoff
