// The gap a bounded abstraction allows (docs/semantics.md "Bounded window"): the probability
// mass that reaches a state beyond the window, under one schedule and under the worst one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

// "auto (epsilon 0.001)" or "K = 4": how reports name the window of MdpProvenance::window.
std::string window_label(const std::string& window, double epsilon);

// True when some state was left unbuilt: only then do the files carry the window and its gap.
bool is_bounded(const TriangularMdp& mdp);
std::size_t built_state_count(const TriangularMdp& mdp);
// The choices whose off-law's survivors were sent to coll because their successor is not built.
std::size_t pruned_choice_count(const TriangularMdp& mdp);

// The probability of reaching a state that is not built, from the initial state, under the
// schedule taking choice k at state s with probability(s, k): by the bound, P_targ and P_coll of
// the full MDP lie within this of the bounded MDP's. 0 for an unbounded MDP.
double pruned_mass(const TriangularMdp& mdp, const std::function<double(StateId, std::size_t)>& probability);
double pruned_mass(const TriangularMdp& mdp, const std::vector<std::uint8_t>& choice_by_state);
// The most any schedule can send beyond the window (one backward pass maximizing the pruned mass).
double worst_case_pruned_mass(const TriangularMdp& mdp);

}  // namespace tradeoff
