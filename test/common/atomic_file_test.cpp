// AtomicFile: the final name appears only on commit(), an abandoned file leaves the previous
// content and no temporary, and remove_pending_temporaries() (what the SIGINT/SIGTERM handler
// calls) removes exactly the temporaries of files still open, however many were opened before.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <vector>

#include <unistd.h>

#include "common/atomic_file.h"
#include "common/input_error.h"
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

// A full disk for real: the temporary is made a link to /dev/full, whose every write fails with
// ENOSPC. The error names the file and the system's reason; the previous file stays.
TEST(AtomicFile, FullDiskNamesTheFileAndTheSystemsReason) {
  ScratchDir dir;
  write_file_atomically(dir / "a.txt", "old");
  const std::string tmp = dir / ("a.txt.tmp." + std::to_string(::getpid()));
  ASSERT_EQ(::symlink("/dev/full", tmp.c_str()), 0);
  try {
    AtomicFile f(dir / "a.txt");
    f.stream() << std::string(200000, 'x');  // more than the buffer: written before commit
    f.commit();
    ADD_FAILURE() << "commit() succeeded on a full disk";
  } catch (const EnvironmentError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(dir / "a.txt"), std::string::npos) << what;
    EXPECT_NE(what.find("No space left on device"), std::string::npos) << what;
    EXPECT_EQ(e.error_number(), ENOSPC);
  }
  EXPECT_EQ(slurp(dir / "a.txt"), "old");
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"a.txt"}));
}

TEST(AtomicFile, MissingDirectoryNamesThePathAndTheReason) {
  ScratchDir dir;
  try {
    AtomicFile f(dir / "missing/a.txt");
    ADD_FAILURE() << "created a file in a missing directory";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "missing/a.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tradeoff
