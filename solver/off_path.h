// The one rule for the rows of schedule.csv that a schedule never uses (docs/solver.md,
// "schedule.csv"): a decision state the schedule reaches with probability 0 takes its first offered
// choice, so that schedules with the same choices where they matter write identical files.
#pragma once

#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/policy.h"

namespace tradeoff {

// reached[s]: state s has positive probability under `policy` from the initial state (every action
// of positive probability, every transition of positive probability followed).
std::vector<bool> states_reached(const TriangularMdp& mdp, const Policy& policy);

// `policy` with every decision state it does not reach set to its first choice (in our MDPs the
// action of sigma_on: `on` at s_i^i, `sbo` where the boot fits, else `off`; `end` at s_n^j), the
// choice the LP already takes where nothing flows and the robot takes beyond a bounded window.
// Rows the policy reaches, randomized or not, are kept exactly; the values do not change.
Policy with_canonical_off_path(const TriangularMdp& mdp, const Policy& policy);

}  // namespace tradeoff
