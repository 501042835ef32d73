// PRISM formulas and labels that say where a state of the triangular MDP is, so that properties
// can name waypoints instead of state indices: wp (decision point i), lastloc (waypoint j of the
// last localization), the labels "localized" and "done"; with several localization modules also
// lastmod (the module m of s_i^{j,m}) and a label "by_NAME" per module. Shared by every model
// file over s.
#pragma once

#include <iosfwd>
#include <string>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

// The right-hand side of `formula wp`: i for s = s_i^j, -1 for coll, targ, free and anything
// after them (SINK). A binary search over the row starts i + K i(i-1)/2, so that its depth is about
// log2(n) and PRISM parses and evaluates it fast for long missions.
std::string waypoint_formula(const TriangularMdp& mdp);

// The formulas wp and lastloc (triangular MDPs only) and the labels "localized" (s_i^i, triangular
// only) and "done" (coll, targ or free), each with a comment. The model file must define the
// constants COLL, TARG, FREE of the states it has.
void write_state_formulas(const TriangularMdp& mdp, std::ostream& out);

}  // namespace tradeoff::exporters
