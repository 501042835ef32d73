// WeightedSumOracle: the exact solver of one scalarized problem, min over schedules of
// sum_k w_k cost_k (cost = -P_targ for P_targ, the objective itself otherwise). The MDP is
// acyclic, so one backward pass in topological order gives the optimal value of every state
// and an optimal deterministic memoryless schedule (Bellman: V(s) = r(s) + min_a [c(s,a) +
// sum_t P(s,a,t) V(t)]). Ties in the primary weights are broken by secondary weights, so that a
// weight vector with zeros still yields a Pareto-optimal schedule. Not thread-safe per object.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "solver/compiled_mdp.h"
#include "solver/objective.h"

namespace tradeoff {

// Weights on the five costs, indexed by static_cast<int>(Objective).
using CostWeights = std::array<double, 5>;

class WeightedSumOracle {
 public:
  explicit WeightedSumOracle(const CompiledMdp& mdp) : mdp_(mdp) {}

  // Fills `choice` (by position) with an optimal deterministic schedule; returns its optimal
  // primary value at the initial state (the caller should evaluate the schedule by a forward
  // pass for its exact objective vector). Primary values within `tie_tolerance` (relative to
  // their magnitude plus one) count as ties and are decided by the secondary weights.
  double solve(const CostWeights& primary, const CostWeights& secondary,
               std::vector<std::uint8_t>& choice, double tie_tolerance = 1e-12);

 private:
  const CompiledMdp& mdp_;
  std::vector<double> v1_, v2_;
};

}  // namespace tradeoff
