// start_worker_threads: starts the worker threads of the tool's parallel loops (abstraction,
// Pareto refinement, validation, figures), fewer when the system refuses one (a thread or
// process limit: std::system_error), so that a limit slows a run down instead of ending it.
// Every parallel loop's results are independent of the thread count, so fewer is never wrong.
#pragma once

#include <system_error>
#include <thread>
#include <vector>

namespace tradeoff {

// Starts body(t) on a new thread for t = first, first + 1, ... < last, stopping at the first
// thread the system cannot create. Returns the started threads (the caller joins them); the
// caller runs body(t) itself for every t from first + started.size() on that it still needs.
template <class Body>
std::vector<std::thread> start_worker_threads(unsigned first, unsigned last, Body body) {
  std::vector<std::thread> pool;
  pool.reserve(last > first ? last - first : 0);
  for (unsigned t = first; t < last; ++t) {
    try {
      pool.emplace_back(body, t);
    } catch (const std::system_error&) {
      break;
    }
  }
  return pool;
}

}  // namespace tradeoff
