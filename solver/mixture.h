// Turning a point of the front into a schedule: a convex combination of deterministic
// schedules (e.g. Pareto vertices) is achieved by the randomized memoryless schedule whose
// occupation measure is the same combination of theirs, pi(a|s) = x(s,a) / sum_a x(s,a);
// its objective vector is the same combination of theirs (linearity), up to rounding.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/policy.h"

namespace tradeoff {

// `choices[k]` is a deterministic schedule (choice per MDP state id), `weights` are >= 0 and
// sum to 1 (std::invalid_argument otherwise).
Policy mixture_policy(const TriangularMdp& mdp, const std::vector<std::vector<std::uint8_t>>& choices,
                      const std::vector<double>& weights);

}  // namespace tradeoff
