// The schedules that use one localization module only: an MDP with several modules restricted to
// one of them, so that the solver's queries answer "the best schedule with this module alone".
#pragma once

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

// A copy of `mdp` without the on and sbo choices of every module but `module`: s_0^0 offers on
// with `module` and off, and off-diagonal states sbo with `module` only. The other modules'
// states stay, reached by nothing. States and module names are kept, so that a schedule made on
// the copy (schedule_from_policy) is a schedule of `mdp` too.
TriangularMdp restricted_to_module(const TriangularMdp& mdp, int module);

}  // namespace tradeoff
