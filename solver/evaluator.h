// Forward evaluation of schedules on a CompiledMdp: the flow of probability from the initial
// state, swept in topological order, gives every objective exactly (up to rounding) and the
// occupation measure x(s, a) = flow(s) pi(a | s). Internal to the solver.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/compiled_mdp.h"
#include "solver/objective.h"
#include "solver/policy.h"

namespace tradeoff {

// `choice[p]` is the local choice index taken at position p.
ObjectiveValues evaluate_deterministic(const CompiledMdp& m, const std::vector<std::uint8_t>& choice,
                                       std::vector<double>* state_flow = nullptr);
// `prob[c]` = pi(c | its state) for every compiled choice c; `occupation` gets x(c).
ObjectiveValues evaluate_randomized(const CompiledMdp& m, const std::vector<double>& prob,
                                    std::vector<double>* occupation = nullptr);

// Conversions between the MDP-ordered types and compiled (topological) order.
std::vector<double> compiled_probabilities(const CompiledMdp& m, const Policy& policy);
Policy policy_from_compiled(const CompiledMdp& m, const TriangularMdp& mdp,
                            const std::vector<double>& prob);
// Choice by MDP state id -> by position, and back.
std::vector<std::uint8_t> to_positions(const CompiledMdp& m, const std::vector<std::uint8_t>& by_state);
std::vector<std::uint8_t> to_states(const CompiledMdp& m, const std::vector<std::uint8_t>& by_position);

// pi(a|s) = x(s,a) / sum_a x(s,a); states with no flow take their first choice.
std::vector<double> probabilities_from_occupation(const CompiledMdp& m, const std::vector<double>& x);

}  // namespace tradeoff
