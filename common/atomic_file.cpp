#include "common/atomic_file.h"

#include <limits.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tradeoff {
namespace {

// The temporaries a signal handler must remove. A handler may only touch lock-free atomics and
// call async-signal-safe functions (unlink), so the table is a fixed array of slots with their
// own path buffers rather than a container behind a mutex. A slot is written while `claimed` and
// readable only once `live`; a path too long for a slot, or a full table, is simply not
// registered (its temporary can then survive a signal, never a normal exit).
enum SlotState : int { kFree = 0, kClaimed = 1, kLive = 2 };
struct PendingSlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free);
std::array<PendingSlot, 128> g_pending;

int register_pending(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < g_pending.size(); ++i) {
    int expected = kFree;
    if (!g_pending[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_pending[i].path, path.c_str(), path.size() + 1);
    g_pending[i].state.store(kLive, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_pending(int slot) {
  if (slot >= 0) g_pending[static_cast<std::size_t>(slot)].state.store(kFree, std::memory_order_release);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The pid keeps two concurrent processes writing the same directory apart.
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid());
  slot_ = register_pending(tmp_path_);
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    unregister_pending(slot_);  // no destructor runs for an object whose constructor threw
    throw std::runtime_error("cannot create output file " + tmp_path_);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
  unregister_pending(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed for " + tmp_path_);
  out_.close();
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp_path_ + " to " + path_);
  committed_ = true;
  unregister_pending(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void remove_pending_temporaries() {
  for (PendingSlot& slot : g_pending)
    if (slot.state.load(std::memory_order_acquire) == kLive) ::unlink(slot.path);
}

}  // namespace tradeoff
