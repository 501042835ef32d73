// SignalSafePathTable: paths a signal handler must clean up (temporary files, staging folders),
// kept where the handler may read them: fixed slots with lock-free states, no allocation.
#pragma once

#include <limits.h>

#include <array>
#include <atomic>
#include <cstring>
#include <string>

namespace tradeoff {

// A slot is written while `claimed` and read only once `live`. A path too long for a slot, or a
// full table, is not registered (add() returns -1): the caller works as before, only its clean-up
// after a signal is lost, never its normal behaviour.
template <std::size_t Slots>
class SignalSafePathTable {
 public:
  int add(const std::string& path) {
    if (path.size() >= PATH_MAX) return -1;
    for (std::size_t i = 0; i < Slots; ++i) {
      int expected = kFree;
      if (!slots_[i].state.compare_exchange_strong(expected, kClaimed)) continue;
      std::memcpy(slots_[i].path, path.c_str(), path.size() + 1);
      slots_[i].state.store(kLive, std::memory_order_release);
      return static_cast<int>(i);
    }
    return -1;
  }
  void remove(int slot) {
    if (slot >= 0) slots_[static_cast<std::size_t>(slot)].state.store(kFree, std::memory_order_release);
  }
  // Calls f(const char*) for every live path; async-signal-safe if f is.
  template <typename F>
  void for_each(F&& f) const {
    for (const Slot& s : slots_)
      if (s.state.load(std::memory_order_acquire) == kLive) f(static_cast<const char*>(s.path));
  }

 private:
  static_assert(std::atomic<int>::is_always_lock_free);
  enum : int { kFree = 0, kClaimed = 1, kLive = 2 };
  struct Slot {
    std::atomic<int> state{kFree};
    char path[PATH_MAX];
  };
  std::array<Slot, Slots> slots_;
};

}  // namespace tradeoff
