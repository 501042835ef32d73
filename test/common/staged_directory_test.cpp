// StagedDirectory: files written into the staging folder reach the output directory only on
// commit(), replacing the previous ones; abandoned or cleaned up by the signal path, the staging
// folder (with nested folders) disappears and the output directory is untouched.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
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

}  // namespace
}  // namespace tradeoff
