// Synthetic MDPs for tests and benchmarks. random_triangular_mdp imitates the structure of the
// abstraction (on / off / sbo / end, collision risk growing with the distance since the last
// localization, the boot delay, on-laws that wait for convergence) without any simulation;
// random_acyclic_mdp makes small general MDPs for brute-force checks. Deterministic per seed.
#pragma once

#include <cstdint>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

struct RandomTriangularOptions {
  int waypoints = 10;
  std::uint64_t particles = 10000;
  std::uint64_t seed = 1;
  double boot_time_s = 5.0;
  double boot_energy_j = 40.0;
  double base_power_w = 42.0;
  double on_power_w = 8.0;
};
TriangularMdp random_triangular_mdp(const RandomTriangularOptions& options);

struct RandomAcyclicOptions {
  int decision_states = 6;
  int max_choices = 2;       // each decision state gets 1..max_choices choices
  int max_successors = 3;    // each choice 1..max_successors targets (later states or sinks)
  std::uint64_t seed = 1;
};
// A general MDP (TriangularMdp::general): decision states 0..D-1 (initial 0), then coll, targ,
// free with absorbing `stay` choices. Rewards are random and non-negative.
TriangularMdp random_acyclic_mdp(const RandomAcyclicOptions& options);

}  // namespace tradeoff
