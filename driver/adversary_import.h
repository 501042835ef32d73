// An adversary exported by PRISM (`-exportadv`, LP method) turned into a schedule of our MDP,
// with every line checked against the MDP: the states it names exist, the actions are offered
// there, each transition exists with the MDP's probability, and each state's weights sum to 1.
// Used for the driver's own LP runs and for `tradeoff schedule OUT --from-adversary FILE`.
#pragma once

#include <cstddef>
#include <string>

#include "abstraction/triangular_mdp.h"
#include "driver/prism_explicit_files.h"
#include "driver/prism_strategy.h"

namespace tradeoff {

// Each line's p = pi(a | s) x P(s, a, s') is printed with 6 significant digits, so sums and
// ratios of them are exact to about 5e-6; these bounds leave room for that and nothing else.
inline constexpr double kAdversaryWeightSumTolerance = 1e-5;
inline constexpr double kAdversaryTransitionRelativeTolerance = 1e-4;

// Throws InputError naming the adversary file and line when a line does not fit the MDP. The
// indices are mapped through `states` (its variable `s`; `s` = state count is model.prism's
// SINK, whose lines are skipped). `hint` ends the message of a line that names a state, action or
// transition the MDP does not have (what may have gone wrong, in the caller's terms).
void check_adversary_against_mdp(const TriangularMdp& mdp, const AdversaryFile& adversary,
                                 const std::string& adversary_path, const StatesFile& states,
                                 const std::string& states_path, const std::string& hint = "");

struct ImportedAdversary {
  PrismStrategy strategy;   // its policy already follows the off-path rule (solver/off_path.h)
  std::string mapping;      // how PRISM's indices were mapped, for the message and the file
};

// Reads `adversary_path` and maps it onto `mdp`. With `states_path` (the `-exportstates` file of
// the same run) indices go through its variable `s`; without it PRISM's indices must be our state
// ids: a header of state_count() states (the explicit files) or state_count() + 1 (model.prism,
// the last being SINK, when PRISM reached every state). Throws InputError naming the file and line.
ImportedAdversary import_adversary(const TriangularMdp& mdp, const std::string& adversary_path,
                                   const std::string& states_path = "");

}  // namespace tradeoff
