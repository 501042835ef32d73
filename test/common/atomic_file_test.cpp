// AtomicFile: the final name appears only on commit(), an abandoned file leaves the previous
// content and no temporary, and remove_pending_temporaries() (what the SIGINT/SIGTERM handler
// calls) removes exactly the temporaries of files still open, however many were opened before.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "common/atomic_file.h"
#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::list_tree;
using testing::slurp;
using testing::ScratchDir;

TEST(AtomicFile, FinalNameAppearsOnlyOnCommit) {
  ScratchDir dir;
  AtomicFile f(dir / "a.txt");
  f.stream() << "new";
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
  EXPECT_EQ(list_tree(dir.path()).size(), 1u);  // the temporary
  f.commit();
  EXPECT_EQ(slurp(dir / "a.txt"), "new");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"a.txt"}));
}

TEST(AtomicFile, AbandonedFileKeepsThePreviousContent) {
  ScratchDir dir;
  write_file_atomically(dir / "a.txt", "old");
  { AtomicFile f(dir / "a.txt"); f.stream() << "half-written"; }
  EXPECT_EQ(slurp(dir / "a.txt"), "old");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"a.txt"}));
}

TEST(AtomicFile, SignalCleanUpRemovesOnlyOpenTemporaries) {
  ScratchDir dir;
  write_file_atomically(dir / "done.txt", "kept");
  AtomicFile open_file(dir / "open.txt");
  open_file.stream() << "x";
  open_file.stream().flush();
  remove_pending_temporaries();
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"done.txt"}));
  remove_pending_temporaries();  // a second call is harmless
  EXPECT_EQ(slurp(dir / "done.txt"), "kept");
}

TEST(AtomicFile, SlotsAreReusedAfterManyFilesAndFailedOpens) {
  ScratchDir dir;
  // Far more files than the signal table has slots, opened and closed one after another, and
  // constructors that throw (missing directory): neither may use up the table.
  for (int i = 0; i < 1000; ++i) write_file_atomically(dir / ("f" + std::to_string(i % 10)), "v");
  for (int i = 0; i < 300; ++i) EXPECT_THROW(AtomicFile(dir / "missing/x"), std::runtime_error);
  AtomicFile last(dir / "last.txt");
  EXPECT_EQ(list_tree(dir.path()).size(), 11u);  // f0..f9 and last's temporary
  remove_pending_temporaries();
  EXPECT_EQ(list_tree(dir.path()).size(), 10u);  // the temporary was still registered
}

TEST(AtomicFile, ManyOpenAtOnceAllCommit) {
  ScratchDir dir;
  std::vector<std::unique_ptr<AtomicFile>> files;
  for (int i = 0; i < 300; ++i) {
    files.push_back(std::make_unique<AtomicFile>(dir / ("g" + std::to_string(i))));
    files.back()->stream() << i;
  }
  for (auto& f : files) f->commit();
  EXPECT_EQ(list_tree(dir.path()).size(), 300u);
  EXPECT_EQ(slurp(dir / "g299"), "299");
}

}  // namespace
}  // namespace tradeoff
