// Building the TriangularMdp from a Scenario by particle simulation (DESIGN.md "The
// abstraction"): one forward simulation per diagonal j from B~_j, diagonals in parallel, every
// random number keyed by (seed, j, i, action) so the result is identical for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "abstraction/triangular_mdp.h"
#include "common/memory_budget.h"

namespace tradeoff {

struct BuildOptions {
  std::uint64_t particles = 0;  // 0: the scenario's value
  std::uint64_t seed = 0;       // used only when seed_set
  bool seed_set = false;
  unsigned threads = 1;
  bool show_progress = true;    // on stderr, when it is a terminal
  std::size_t max_memory_bytes = 0;  // refuse to build above this; 0: default_memory_cap_bytes()
  std::optional<AbstractionWindow> window;  // --window: instead of the scenario's abstraction.window
  std::optional<double> window_epsilon;     // --window-epsilon: instead of abstraction.window_epsilon
};

// The window build_mdp bounds the abstraction by: the scenario's, or the options' where given.
// Throws InputError (source "command line") for an epsilon without an automatic window or out of (0, 1).
AbstractionWindow resolve_window(const Scenario& scenario, const BuildOptions& options);
// Parses --window: "full", "auto" or a positive integer K, with epsilon unset (NaN), so that
// resolve_window keeps the scenario's. Throws InputError naming --window.
AbstractionWindow parse_window(const std::string& text);

struct BuildStats {
  double build_time_s = 0.0;
  std::uint64_t particle_steps = 0;
  double particle_steps_per_s() const { return build_time_s > 0 ? particle_steps / build_time_s : 0.0; }
};

// Half of the machine's physical memory: the default cap for --max-memory.
std::size_t default_memory_cap_bytes();
// What build_mdp will allocate for this many particles and threads (estimated before allocating).
std::size_t estimate_build_memory_bytes(const Scenario& scenario, std::uint64_t particles,
                                        unsigned threads);

// The same estimate by what drives it: particles x threads, the triangle's states (waypoints
// squared), the on-chain beliefs (waypoints x particles), each named with its field.
std::vector<MemoryPart> build_memory_parts(const Scenario& scenario, std::uint64_t particles, unsigned threads,
                                           bool particles_from_command_line);

// Throws InputError when build_mdp(scenario, options) would need more memory than the cap, so
// that commands can refuse before they create any output file.
void check_build_memory(const Scenario& scenario, const BuildOptions& options);

// Throws InputError when the memory estimate exceeds the cap or a law is unreachable.
TriangularMdp build_mdp(const Scenario& scenario, const BuildOptions& options,
                        BuildStats* stats = nullptr);

}  // namespace tradeoff
