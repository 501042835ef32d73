// Whether every schedule of a triangular MDP collides with probability 1, and if so how far the
// particles get: the CLI's warning for a route no schedule can drive (one that cuts through a
// wall between two free waypoints). Exact: it follows the transitions with a non-zero count.
#pragma once

#include <optional>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

struct CertainCollision {
  // The furthest decision point i that some particle reaches under some schedule: every
  // particle that gets there collides later, in law i+1 or in a boot that starts there.
  int last_decision_point_reached = 0;
};

// Empty when some schedule reaches targ or free with positive probability, or for a general
// (non-triangular) MDP.
std::optional<CertainCollision> certain_collision(const TriangularMdp& mdp);

}  // namespace tradeoff
