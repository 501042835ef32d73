// Turning PRISM's exported adversary back into our Policy: each adversary state index is
// mapped to an MDP state through the states file PRISM wrote in the same run (variable `s` of
// the exported model = our state id; SINK, which exists only in the PRISM model, is skipped),
// and each action name to that state's choice. Per-state weights are normalized, which cancels
// the 6-significant-digit rounding of the file up to about 1e-6.
#pragma once

#include <cstddef>
#include <string>

#include "abstraction/triangular_mdp.h"
#include "driver/prism_explicit_files.h"
#include "solver/policy.h"

namespace tradeoff {

struct PrismStrategy {
  Policy policy;
  std::size_t states_with_lines = 0;  // MDP states the adversary gives a distribution for
  // States PRISM reached with zero weight or not at all (no lines): they take their first
  // choice, as the embedded solver does for states without flow; irrelevant to the values.
  std::size_t states_filled = 0;
};

// Throws InputError (naming the adversary or states file and the line) when the files do not
// fit the MDP: different state counts, an `s` value out of range, an action the state does not
// offer, or no action column (an adversary exported without -lp).
PrismStrategy policy_from_adversary(const TriangularMdp& mdp, const AdversaryFile& adversary,
                                    const std::string& adversary_path, const StatesFile& states,
                                    const std::string& states_path);

}  // namespace tradeoff
