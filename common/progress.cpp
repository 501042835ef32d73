#include "common/progress.h"

#include <unistd.h>

#include <cstdio>

namespace tradeoff {
namespace {
std::atomic<bool> g_enabled{true};
}

bool Progress::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }
void Progress::set_enabled(bool enabled) { g_enabled = enabled; }

Progress::Progress(std::string what, std::uint64_t total, std::string unit)
    : what_(std::move(what)),
      total_(total),
      unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_),
      active_(g_enabled && stderr_is_terminal()) {}

Progress::~Progress() {
  if (active_) draw(true);
}

void Progress::advance(std::uint64_t amount) {
  done_ += amount;
  if (!active_) return;
  auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(false);
}

void Progress::draw(bool final) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::uint64_t done = done_.load();
  double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  // The time left assumes the rest goes at the rate so far; shown once something is done.
  char left[48] = "";
  if (!final && done > 0 && done < total_)
    std::snprintf(left, sizeof left, ", ~%.0f s left",
                  elapsed * static_cast<double>(total_ - done) / static_cast<double>(done));
  std::fprintf(stderr, "\r%s: %llu/%llu %s (%.0f%%, %.1f s%s)%s\033[K", what_.c_str(),
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
               unit_.c_str(), pct, elapsed, left, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace tradeoff
