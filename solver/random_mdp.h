// Synthetic MDPs for tests and benchmarks. random_triangular_mdp imitates the structure of the
// abstraction (on / off / sbo / end, collision risk growing with the distance since the last
// localization, the boot delay, on-laws that wait for convergence) without any simulation;
// random_acyclic_mdp makes small general MDPs for brute-force checks. Deterministic per seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

// One localization module of a synthetic MDP with several: its costs, how much its on-law cuts
// the collision risk, and how long its on-laws take relative to the nominal law.
struct RandomModule {
  std::string name;
  double boot_time_s = 5.0;
  double boot_energy_j = 40.0;
  double on_power_w = 8.0;
  double risk_factor = 0.3;     // on-law risk = this x the law's base risk
  double on_time_factor = 1.0;  // on-law duration = this x the law's drawn on-law duration
};

struct RandomTriangularOptions {
  int waypoints = 10;
  std::uint64_t particles = 10000;
  std::uint64_t seed = 1;
  double boot_time_s = 5.0;
  double boot_energy_j = 40.0;
  double base_power_w = 42.0;
  double on_power_w = 8.0;
  // Two or more: an MDP with states s_i^{j,m} and actions on:m / sbo:m (the fields above other
  // than base_power_w are then unused); empty: the one-module MDP of the fields above.
  std::vector<RandomModule> modules;
};
TriangularMdp random_triangular_mdp(const RandomTriangularOptions& options);

// The two-module example the tests share: a cheap, coarse "gnss" (short boot, low power, cuts
// the risk less) and an expensive, precise "lidar", `particles` particles a state.
RandomTriangularOptions two_module_options(int waypoints, std::uint64_t seed, std::uint64_t particles = 40);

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
