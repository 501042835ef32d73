// The environment refusing: an output path under a regular file, a file size limit, a full disk,
// a file system out of inodes and a read-only one (a small tmpfs in a private mount namespace,
// where the system allows one), a thread limit, a process limit. Each is exit 5 with the path and the system's
// reason, and leaves the output directory as it was (or nothing at all), never a staging folder
// or a temporary.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include <cstring>

#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::list_tree;
using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;

const std::string kTiny = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";

std::map<std::string, std::string> contents(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const std::string& name : list_tree(dir))
    if (!fs::is_directory(dir + "/" + name)) files[name] = slurp(dir + "/" + name);
  return files;
}

void expect_no_leftovers(const std::string& dir) {
  for (const std::string& name : list_tree(dir)) {
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << "staging folder left: " << name;
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << name;
  }
}

TEST(EnvironmentErrors, OutputBelowARegularFileIsExit5WithThePathAndTheReason) {
  ScratchDir scratch;
  std::ofstream(scratch / "file") << "a regular file\n";
  const std::string out = scratch / "file/out";
  const std::vector<std::vector<std::string>> commands = {
      {"abstract", kTiny, "-o", out, "-N", "50", "-q"},
      {"export", kTiny, "-o", out, "-N", "50", "-q"},
      {"run", kTiny, "-o", out, "-N", "50", "-R", "5", "-q", "--no-figures"}};
  for (const auto& args : commands) {
    const auto r = run_cli(args, scratch.path());
    EXPECT_EQ(r.exit_code, 5) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(scratch / "file"), "a regular file\n");
}

// RLIMIT_FSIZE with SIGXFSZ ignored: every write past the limit fails with EFBIG, as a write to
// a full disk fails with ENOSPC, without needing a file system to fill.
TEST(EnvironmentErrors, FileSizeLimitIsExit5AndLeavesNoFile) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  const auto limit = [] {
    ::signal(SIGXFSZ, SIG_IGN);  // kept across exec: the write fails instead of killing
    struct rlimit rl {8192, 8192};
    ::setrlimit(RLIMIT_FSIZE, &rl);
  };
  const auto r = run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch.path(), limit);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  // Nothing of the failed run stays: no mdp.json, no scenario.hash, no staging folder.
  EXPECT_TRUE(list_tree(out).empty()) << "files left in a fresh output directory";
}

// A small tmpfs mounted in a private mount namespace of this test process (root only; skipped
// where the system refuses). Unmounted at the end.
class SmallDisk : public ::testing::Test {
 protected:
  bool mount_disk(const std::string& options) {
    if (::unshare(CLONE_NEWNS) != 0) return false;
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return false;
    disk_ = scratch_ / "disk";
    fs::create_directories(disk_);
    if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, options.c_str()) != 0) return false;
    mounted_ = true;
    return true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
  }
  // Fills the disk's space (not its inodes): one file grown until ENOSPC.
  void fill_disk() {
    std::ofstream fill(disk_ + "/fill", std::ios::binary);
    const std::string block(4096, 'x');
    while (fill.write(block.data(), static_cast<std::streamsize>(block.size())) && fill.flush()) {
    }
  }
  ScratchDir scratch_;
  std::string disk_;
  bool mounted_ = false;
};

TEST_F(SmallDisk, FullDiskIsExit5AndLeavesThePreviousOutputs) {
  if (!mount_disk("size=2m,nr_inodes=4096")) GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const std::string out = disk_ + "/out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch_.path()).exit_code, 0);
  const auto before = contents(out);
  ASSERT_TRUE(before.count("mdp.json") && before.count("model.prism"));
  fill_disk();
  // Other particles, so every file of the new abstraction would differ.
  const auto r = run_cli({"abstract", kTiny, "-o", out, "-N", "120", "-q"}, scratch_.path());
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_EQ(contents(out), before) << "previous outputs changed";
  expect_no_leftovers(out);
}

TEST_F(SmallDisk, NoInodesIsExit5AndLeavesThePreviousOutputs) {
  if (!mount_disk("size=64m,nr_inodes=64")) GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const std::string out = disk_ + "/out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch_.path()).exit_code, 0);
  const auto before = contents(out);
  for (int k = 0; k < 1000; ++k) {  // every inode left, no byte of space
    std::ofstream f(disk_ + "/i" + std::to_string(k));
    if (!f) break;
  }
  const auto r = run_cli({"abstract", kTiny, "-o", out, "-N", "120", "-q"}, scratch_.path());
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(contents(out), before) << "previous outputs changed";
  expect_no_leftovers(out);
}

// A read-only file system (the small disk remounted read-only; chmod would not stop root, who
// runs the tests in CI): `pareto` cannot add its files to OUT, says so, and changes nothing.
TEST_F(SmallDisk, ReadOnlyFileSystemIsExit5AndChangesNothing) {
  if (!mount_disk("size=8m")) GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const std::string out = disk_ + "/out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch_.path()).exit_code, 0);
  const auto before = contents(out);
  ASSERT_EQ(::mount(nullptr, disk_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0) << std::strerror(errno);
  const auto r = run_cli({"pareto", out}, scratch_.path());
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_EQ(contents(out), before);
}

// Threads the system refuses: with RLIMIT_STACK at 256 MiB every thread's stack is 256 MiB, and an
// address-space limit of 2 GiB grants only a few of the 64 asked for (RLIMIT_NPROC would be the
// direct limit, but root is exempt from it).
TEST(EnvironmentErrors, RefusedThreadsAreExit5NotATerminate) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space for its shadow memory, so the process
  // cannot start at all under a 2 GiB RLIMIT_AS; the Release pass runs this test.
  GTEST_SKIP() << "needs a 2 GiB address-space limit, which an AddressSanitizer build cannot start under";
#endif
  ScratchDir scratch;
  const std::string out = scratch / "out";
  const auto limit = [] {
    struct rlimit stack {std::size_t{256} << 20, std::size_t{256} << 20};
    ::setrlimit(RLIMIT_STACK, &stack);
    struct rlimit as {std::size_t{2} << 30, std::size_t{2} << 30};
    ::setrlimit(RLIMIT_AS, &as);
  };
  const auto r = run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q", "--threads", "64"}, scratch.path(), limit);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("worker threads"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 64"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Resource temporarily unavailable"), std::string::npos) << r.err;
  EXPECT_TRUE(list_tree(out).empty()) << "files left in a fresh output directory";
}

// The per-user process limit (RLIMIT_NPROC counts every thread of the user): `tradeoff` runs as
// the unprivileged user nobody (root is exempt from the limit) with room for its main thread and
// three more, and asks for eight worker threads. A copy of the binary and of the scenario in a
// scratch folder open to nobody keep the build tree's permissions out of it.
TEST(EnvironmentErrors, AProcessLimitIsExit5NotATerminate) {
  if (::geteuid() != 0) {
    GTEST_SKIP() << "needs root to run tradeoff as the user nobody under RLIMIT_NPROC";
  }
  ScratchDir scratch;
  const std::string binary = scratch / "tradeoff", scenario = scratch / "tiny.yaml", out = scratch / "out";
  std::filesystem::copy_file(TRADEOFF_BINARY, binary);
  std::filesystem::copy_file(kTiny, scenario);
  std::filesystem::permissions(scratch.path(), std::filesystem::perms::all);
  const auto as_nobody = [] {
    constexpr uid_t kNobody = 65534;
    if (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0) ::_exit(90);
    struct rlimit nproc {4, 4};
    if (::setrlimit(RLIMIT_NPROC, &nproc) != 0) ::_exit(91);
  };
  const auto r = run_cli({"abstract", scenario, "-o", out, "-N", "100", "-q", "--threads", "8"}, scratch.path(),
                         as_nobody, binary);
  ASSERT_NE(r.exit_code, 90) << "cannot become the user nobody";
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("worker threads"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Resource temporarily unavailable"), std::string::npos) << r.err;
  EXPECT_TRUE(list_tree(out).empty()) << "files left in a fresh output directory";
}

}  // namespace
}  // namespace tradeoff
