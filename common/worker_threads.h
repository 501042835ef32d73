// run_worker_threads: the one way the libraries start worker threads (abstraction, validation,
// the Pareto front, figures). A thread the system refuses (a thread or process limit, no memory
// for its stack) ends the call with an EnvironmentError instead of std::terminate.
#pragma once

#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "common/input_error.h"

namespace tradeoff {

// Runs worker(0) on the calling thread and worker(1) .. worker(count - 1) on new threads, and
// joins them all. If thread k cannot be started, calls stop() (which must make the running
// workers return soon, e.g. by exhausting their shared work counter), joins the threads already
// started, and throws EnvironmentError naming the thread count and the system's reason; worker(0)
// is not run then. Exceptions of the workers are theirs to collect.
template <typename Worker, typename Stop>
void run_worker_threads(unsigned count, Worker&& worker, Stop&& stop) {
  std::vector<std::thread> pool;
  pool.reserve(count > 1 ? count - 1 : 0);
  int refused = 0;
  unsigned refused_at = 0;
  for (unsigned t = 1; t < count; ++t) {
    try {
      pool.emplace_back(worker, t);
    } catch (const std::system_error& e) {
      refused = e.code().value();
      refused_at = t;
      break;
    }
  }
  if (refused == 0) worker(0u);
  else stop();
  for (std::thread& th : pool) th.join();
  if (refused != 0)
    throw EnvironmentError("worker threads",
                           "the system refused thread " + std::to_string(refused_at + 1) + " of " +
                               std::to_string(count) +
                               " (a thread or process limit, or no memory for its stack); expected fewer --threads",
                           refused);
}

}  // namespace tradeoff
