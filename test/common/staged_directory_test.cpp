// StagedDirectory: files written into the staging folder reach the output directory only on
// commit(), replacing the previous ones; abandoned or cleaned up by the signal path, the staging
// folder (with nested folders) disappears and the output directory is untouched; a commit cut
// short is finished by the next command.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::list_tree;
using testing::slurp;
using testing::ScratchDir;

// A previous run's outputs: report.md and figures/a.dat.
void previous_run(const ScratchDir& dir) {
  fs::create_directories(dir / "figures");
  write_file_atomically(dir / "report.md", "old report");
  write_file_atomically(dir / "figures/a.dat", "old a");
}

void stage_new_run(const StagedDirectory& staged) {
  fs::create_directories(staged.path() + "/figures/deep");
  write_file_atomically(staged.path() + "/report.md", "new report");
  write_file_atomically(staged.path() + "/figures/a.dat", "new a");
  write_file_atomically(staged.path() + "/figures/deep/b.dat", "new b");
}

TEST(StagedDirectory, CommitMovesEveryFileOverThePreviousOnes) {
  ScratchDir dir;
  previous_run(dir);
  {
    StagedDirectory staged(dir.path());
    EXPECT_EQ(fs::path(staged.path()).parent_path(), fs::path(dir.path()));
    stage_new_run(staged);
    EXPECT_EQ(slurp(dir / "report.md"), "old report");  // nothing visible before commit
    staged.commit();
  }
  EXPECT_EQ(slurp(dir / "report.md"), "new report");
  EXPECT_EQ(slurp(dir / "figures/a.dat"), "new a");
  EXPECT_EQ(slurp(dir / "figures/deep/b.dat"), "new b");
  EXPECT_EQ(list_tree(dir.path()),
            (std::set<std::string>{"report.md", "figures", "figures/a.dat", "figures/deep", "figures/deep/b.dat"}));
}

TEST(StagedDirectory, AbandonedRunLeavesThePreviousOutputs) {
  ScratchDir dir;
  previous_run(dir);
  const auto before = list_tree(dir.path());
  {
    StagedDirectory staged(dir.path());
    stage_new_run(staged);
  }
  EXPECT_EQ(list_tree(dir.path()), before);
  EXPECT_EQ(slurp(dir / "report.md"), "old report");
}

TEST(StagedDirectory, SignalCleanUpRemovesTheWholeStagingTree) {
  ScratchDir dir;
  previous_run(dir);
  const auto before = list_tree(dir.path());
  StagedDirectory staged(dir.path());
  stage_new_run(staged);
  for (int i = 0; i < 300; ++i)  // more entries than one getdents64 buffer holds
    write_file_atomically(staged.path() + "/figures/f" + std::to_string(i) + ".dat", std::string(10, 'x'));
  remove_staged_directories();
  EXPECT_FALSE(fs::exists(staged.path()));
  EXPECT_EQ(list_tree(dir.path()), before);
  remove_staged_directories();  // a second call is harmless
}

// A pid no process has: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(StagedDirectory, RemovesWhatDeadProcessesLeft) {
  ScratchDir dir;
  previous_run(dir);
  const std::string dead = std::to_string(dead_pid());
  fs::create_directories(dir / (".partial-" + dead + "/figures"));
  std::ofstream(dir / (".partial-" + dead + "/figures/x.dat")) << "a killed run's file";
  std::ofstream(dir / ("figures/a.dat.tmp." + dead)) << "a killed process's temporary";
  const std::string alive = "report.md.tmp." + std::to_string(::getpid());
  std::ofstream(dir / alive) << "a live process's temporary";
  {
    StagedDirectory staged(dir.path());
    EXPECT_FALSE(fs::exists(dir / (".partial-" + dead)));
    EXPECT_FALSE(fs::exists(dir / ("figures/a.dat.tmp." + dead)));
    EXPECT_TRUE(fs::exists(dir / alive));
  }
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"report.md", "figures", "figures/a.dat", alive}));
}

// What a run killed by SIGKILL in the middle of commit() leaves: its marked staging folder with
// the files not yet moved, the others already in place. The next command finishes the move.
TEST(StagedDirectory, ARunKilledWhileMovingInIsFinishedByTheNextCommand) {
  ScratchDir dir;
  previous_run(dir);
  const std::string staging = ".partial-" + std::to_string(dead_pid());
  fs::create_directories(dir / (staging + "/figures"));
  std::ofstream(dir / (staging + "/.complete"));
  std::ofstream(dir / (staging + "/figures/a.dat")) << "new a";
  write_file_atomically(dir / "report.md", "new report");  // moved in before the kill
  {
    StagedDirectory next(dir.path());
    EXPECT_EQ(slurp(dir / "figures/a.dat"), "new a");
    EXPECT_FALSE(fs::exists(dir / staging));
  }
  EXPECT_EQ(slurp(dir / "report.md"), "new report");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"report.md", "figures", "figures/a.dat"}));
}

// An unmarked folder of a killed run is discarded, whatever it holds (the previous test's
// counterpart: without the marker the run had not finished staging).
TEST(StagedDirectory, AnUnmarkedFolderOfAKilledRunIsDiscarded) {
  ScratchDir dir;
  previous_run(dir);
  const std::string staging = ".partial-" + std::to_string(dead_pid());
  fs::create_directories(dir / staging);
  std::ofstream(dir / (staging + "/report.md")) << "half a report";
  { StagedDirectory next(dir.path()); }
  EXPECT_EQ(slurp(dir / "report.md"), "old report");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"report.md", "figures", "figures/a.dat"}));
}

// A rename that fails in commit() (here a staged file named like a folder of the directory)
// keeps the marked staging folder; the next command refuses naming the file until the obstacle
// is gone, then moves the rest in.
TEST(StagedDirectory, ACommitThatFailsHalfwayIsFinishedOnceTheObstacleIsGone) {
  ScratchDir dir;
  previous_run(dir);
  std::string staging;
  {
    StagedDirectory staged(dir.path());
    staging = staged.path();
    write_file_atomically(staged.path() + "/report.md", "new report");
    write_file_atomically(staged.path() + "/figures", "a file where the directory has a folder");
    EXPECT_THROW(staged.commit(), EnvironmentError);
  }
  ASSERT_TRUE(fs::exists(staging + "/.complete")) << "the failed commit discarded the staged outputs";
  try {
    StagedDirectory next(dir.path());
    ADD_FAILURE() << "the obstacle was moved over or ignored";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "figures"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("interrupted run"), std::string::npos) << e.what();
  }
  fs::remove_all(dir / "figures");
  { StagedDirectory next(dir.path()); }
  EXPECT_EQ(slurp(dir / "report.md"), "new report");
  EXPECT_EQ(slurp(dir / "figures"), "a file where the directory has a folder");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"report.md", "figures"}));
}

TEST(StagedDirectory, ASecondWriterIsRefusedUntilTheFirstIsDone) {
  ScratchDir dir;
  {
    StagedDirectory first(dir.path());
    // flock belongs to the open file: a second open in this process conflicts like another process.
    try {
      StagedDirectory second(dir.path());
      ADD_FAILURE() << "two writers of one directory";
    } catch (const OutputBusyError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.path()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fs::path(first.path()).filename().string()), std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(fs::exists(first.path())) << "the refused writer removed the first one's staging folder";
  }
  EXPECT_NO_THROW(StagedDirectory again(dir.path()));
}

TEST(StagedDirectory, CreatesAMissingDirectoryAndRefusesAFile) {
  ScratchDir dir;
  { StagedDirectory staged(dir / "a/b"); staged.commit(); }
  EXPECT_TRUE(fs::is_directory(dir / "a/b"));
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(StagedDirectory(dir / "file"), EnvironmentError);
  EXPECT_THROW(StagedDirectory(dir / "file/sub"), EnvironmentError);
}

}  // namespace
}  // namespace tradeoff
