// Progress: a one-line progress display on stderr for long work (particles simulated, states
// built, vertices found). It draws only when stderr is a terminal, so pipelines stay quiet.
// Thread-safe: workers call advance() concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace tradeoff {

class Progress {
 public:
  Progress(std::string what, std::uint64_t total, std::string unit);
  ~Progress();  // finishes the line
  void advance(std::uint64_t amount = 1);
  static bool stderr_is_terminal();
  // Tests and --quiet turn the display off everywhere.
  static void set_enabled(bool enabled);

 private:
  void draw(bool final);
  std::string what_;
  std::uint64_t total_;
  std::string unit_;
  std::atomic<std::uint64_t> done_{0};
  std::mutex draw_mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool active_;
};

}  // namespace tradeoff
