#include "common/staged_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/input_error.h"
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

// The pid at the end of NAME.tmp.PID or .partial-PID, or 0.
pid_t trailing_pid(const std::string& name, const std::string& marker) {
  const std::size_t at = name.rfind(marker);
  if (at == std::string::npos) return 0;
  const std::string digits = name.substr(at + marker.size());
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return static_cast<pid_t>(std::stol(digits));
}

bool process_is_gone(pid_t pid) { return pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH; }

// Written into a staging folder when every file is staged, just before they are moved in.
constexpr const char* kCompleteMarker = ".complete";

// Written into a staging folder by replace_output_set: the names (one a line, relative to the
// output directory) of earlier outputs that go when these are moved in, unless staged again.
constexpr const char* kReplacesList = ".replaces";

// Moves every file below `staging` (but the marker and the list) over its name below
// `final_dir`, then removes what the list names and nothing staged replaced.
void move_in(const std::string& staging, const std::string& final_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(staging, ec), end; !ec && it != end; it.increment(ec))
    if (!it->is_directory() && it->path().lexically_relative(staging) != kCompleteMarker &&
        it->path().lexically_relative(staging) != kReplacesList)
      files.push_back(fs::relative(it->path(), staging));
  if (ec) throw EnvironmentError(staging, "cannot list the staging folder", ec.value());
  for (const fs::path& rel : files) {
    const fs::path to = fs::path(final_dir) / rel;
    if (rel.has_parent_path()) {
      fs::create_directories(to.parent_path(), ec);
      if (ec) throw EnvironmentError(to.parent_path().string(), "cannot create the output folder", ec.value());
    }
    fs::rename(fs::path(staging) / rel, to, ec);
    if (ec)
      throw EnvironmentError(to.string(), "cannot move " + (fs::path(staging) / rel).string() + " onto this file",
                             ec.value());
  }
  std::ifstream replaced(fs::path(staging) / kReplacesList);
  for (std::string name; std::getline(replaced, name);) {
    if (name.empty()) continue;
    const bool staged_again = std::any_of(files.begin(), files.end(), [&](const fs::path& rel) {
      return rel == name || *rel.begin() == name;
    });
    if (staged_again) continue;
    fs::remove_all(fs::path(final_dir) / name, ec);
    if (ec) throw EnvironmentError((fs::path(final_dir) / name).string(), "cannot remove this earlier output", ec.value());
  }
}

// Under the lock: no live process writes `dir` through a StagedDirectory, so every staging
// folder is a dead process's (or one of an earlier process with our pid); temporaries are
// removed only when their process is gone (atomic files are also written outside any lock).
// A staging folder with the marker belongs to a process killed while it moved its outputs in
// (SIGKILL cannot be held back): its remaining files are moved in, so that the directory holds
// that run's outputs whole rather than a mix of two runs.
void remove_leftovers(const std::string& dir) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".partial-", 0) == 0 && trailing_pid(name, ".partial-") != 0) {
      stale.push_back(it->path());
      it.disable_recursion_pending();
    } else if (trailing_pid(name, ".tmp.") != 0 && process_is_gone(trailing_pid(name, ".tmp."))) {
      stale.push_back(it->path());
    }
  }
  for (const fs::path& p : stale) {
    if (fs::exists(p / kCompleteMarker, ec)) {
      try {
        move_in(p.string(), p.parent_path().string());
      } catch (const EnvironmentError& e) {
        throw EnvironmentError(e.path(),
                               "cannot finish moving in what an interrupted run staged in " + p.string() +
                                   " (expected it moved in, or that folder removed, by hand)",
                               e.error_number());
      }
    }
    fs::remove_all(p, ec);
  }
}

// The staging folders in `dir` now (named in the refusal: they tell whose lock it is).
std::string staging_folders(const std::string& dir) {
  std::string names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".partial-", 0) == 0) names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

// Opens and locks `dir` (flock on the directory): the descriptor holding the lock, kBusy if
// another process holds it, or kNoLocks on a file system without flock (some network file
// systems: ENOLCK, EINVAL, ENOTSUP), where the command works unlocked as before.
constexpr int kBusy = -1, kNoLocks = -2;
int lock_directory(const std::string& dir) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw EnvironmentError(dir, "cannot open the output directory", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK) return kBusy;
      if (err == ENOLCK || err == EINVAL || err == ENOTSUP || err == EBADF) return kNoLocks;
      throw EnvironmentError(dir, "cannot lock the output directory", err);
    }
    // The directory may have been replaced between open() and flock(): then lock the new one.
    struct stat held {}, now {};
    if (::fstat(fd, &held) == 0 && ::stat(dir.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino)
      return fd;
    ::close(fd);
  }
  throw EnvironmentError(dir, "cannot lock the output directory: it keeps being replaced", 0);
}


double g_lock_wait_s = 0.0;

}  // namespace

void set_lock_wait_seconds(double seconds) { g_lock_wait_s = std::isnan(seconds) || seconds < 0 ? 0.0 : seconds; }

StagedDirectory::StagedDirectory(const std::string& final_dir) : final_(final_dir) {
  std::error_code ec;
  if (fs::exists(final_dir, ec) && !fs::is_directory(final_dir, ec))
    throw EnvironmentError(final_dir, "cannot use this as the output directory", ENOTDIR);
  fs::create_directories(final_dir, ec);
  if (ec) throw EnvironmentError(final_dir, "cannot create the output directory", ec.value());
  lock_fd_ = lock_directory(final_dir);
  if (lock_fd_ == kBusy && g_lock_wait_s > 0) {
    // Polled rather than blocking in flock, so that SIGINT/SIGTERM end the wait as they end work.
    const auto start = std::chrono::steady_clock::now();
    while (lock_fd_ == kBusy &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < g_lock_wait_s) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      lock_fd_ = lock_directory(final_dir);
    }
  }
  if (lock_fd_ == kBusy) {
    const std::string folders = staging_folders(final_dir);
    const std::string waited =
        g_lock_wait_s > 0 ? " (waited " + std::to_string(std::llround(std::min(g_lock_wait_s, 1e15))) + " s)" : "";
    throw OutputBusyError(final_dir + ": another tradeoff process is writing this output directory" +
                          (folders.empty() ? "" : " (staging folder " + folders + ")") + waited +
                          "; expected it to finish first (--wait-lock waits for it), or another -o");
  }
  // Without the lock a live writer's staging folder cannot be told from a dead one's: keep them.
  if (lock_fd_ >= 0) {
    try {
      remove_leftovers(final_dir);
    } catch (...) {
      ::close(lock_fd_);
      throw;
    }
  }
  staging_ = (fs::path(final_dir) / (".partial-" + std::to_string(::getpid()))).string();
  if (::mkdir(staging_.c_str(), 0777) != 0) {
    const int err = errno;
    if (lock_fd_ >= 0) ::close(lock_fd_);
    throw EnvironmentError(staging_, "cannot create the staging folder", err);
  }
  slot_ = g_staging.add(staging_);
}

StagedDirectory::~StagedDirectory() {
  // A commit cut short keeps its folder (with the marker): the next command finishes it.
  if (!committed_ && !moving_in_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  g_staging.remove(slot_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string StagedDirectory::final_path_of(const std::string& staged_file) const {
  return (fs::path(final_) / fs::path(staged_file).lexically_relative(staging_)).string();
}

void StagedDirectory::replace_output_set(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += n + "\n";
  const std::string path = staging_ + "/" + kReplacesList;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw EnvironmentError(path, "cannot write the list of outputs this command replaces", errno);
}

void StagedDirectory::commit() {
  const SignalHold hold;
  const std::string marker = staging_ + "/" + kCompleteMarker;
  const int fd = ::open(marker.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw EnvironmentError(marker, "cannot mark the staged outputs complete", errno);
  ::close(fd);
  // From here the folder is the new outputs whole: no signal path may remove it any more.
  moving_in_ = true;
  g_staging.remove(slot_);
  slot_ = -1;
  move_in(staging_, final_);
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void remove_staged_directories() { g_staging.for_each(remove_tree_signal_safe); }

}  // namespace tradeoff
