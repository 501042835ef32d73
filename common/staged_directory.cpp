#include "common/staged_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/signal_safe_paths.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

SignalSafePathTable<8> g_staging;

// The record getdents64 fills in (glibc declares no type for it).
struct linux_dirent64 {
  unsigned long long d_ino;
  long long d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

// Removes the tree below the open directory `dir_fd` with raw system calls only (getdents64,
// unlinkat, openat), so that a signal handler may call it. Output trees are shallow; deeper
// levels than `depth_left` are left alone rather than risk the handler's stack.
void remove_below(int dir_fd, int depth_left) {
  alignas(8) char buf[4096];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, dir_fd, buf, sizeof buf);
    if (n <= 0) return;
    bool removed_any = false;
    for (long off = 0; off < n;) {
      const auto* e = reinterpret_cast<const linux_dirent64*>(buf + off);
      off += e->d_reclen;
      const char* name = e->d_name;
      if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
      if (e->d_type == DT_DIR) {
        if (depth_left <= 0) continue;
        const int sub = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub >= 0) {
          remove_below(sub, depth_left - 1);
          ::close(sub);
        }
        if (::unlinkat(dir_fd, name, AT_REMOVEDIR) == 0) removed_any = true;
      } else if (::unlinkat(dir_fd, name, 0) == 0) {
        removed_any = true;
      }
    }
    // Entries were removed while reading: start over from the beginning of the directory.
    if (removed_any) ::lseek(dir_fd, 0, SEEK_SET);
  }
}

void remove_tree_signal_safe(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  remove_below(fd, 8);
  ::close(fd);
  ::rmdir(path);
}

// Holds SIGINT and SIGTERM back in this thread for its lifetime; they are delivered on release.
class SignalHold {
 public:
  SignalHold() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalHold() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalHold(const SignalHold&) = delete;
  SignalHold& operator=(const SignalHold&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

StagedDirectory::StagedDirectory(const std::string& final_dir) : final_(final_dir) {
  staging_ = (fs::path(final_dir) / (".partial-" + std::to_string(::getpid()))).string();
  std::error_code ec;
  fs::remove_all(staging_, ec);  // a leftover of an earlier process with this pid
  if (!fs::create_directory(staging_, ec) || ec)
    throw std::runtime_error("cannot create the staging folder " + staging_ + ": " + ec.message());
  slot_ = g_staging.add(staging_);
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  g_staging.remove(slot_);
}

void StagedDirectory::commit() {
  const SignalHold hold;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(staging_))
    if (!e.is_directory()) files.push_back(fs::relative(e.path(), staging_));
  for (const fs::path& rel : files) {
    const fs::path to = fs::path(final_) / rel;
    if (rel.has_parent_path()) fs::create_directories(to.parent_path());
    std::error_code ec;
    fs::rename(fs::path(staging_) / rel, to, ec);
    if (ec) throw std::runtime_error("cannot move " + (fs::path(staging_) / rel).string() + " to " + to.string() +
                                     ": " + ec.message());
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  g_staging.remove(slot_);
  slot_ = -1;
}

void remove_staged_directories() { g_staging.for_each(remove_tree_signal_safe); }

}  // namespace tradeoff
