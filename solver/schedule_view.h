// A readable view of a Schedule along the trajectory, for `tradeoff schedule`: starting at
// s_0^0 it follows the most probable action at each decision point and says where localization
// stays on, is switched off, or is started (booted) again, with the probabilities wherever the
// schedule randomizes and what such a random draw means. With several localization modules it
// names the module of each state and choice ("switch lidar on before waypoint 17") and sums up
// each module's laws, boots and switch-offs along the path. Text only; no printing here.
#pragma once

#include <string>

#include "abstraction/triangular_mdp.h"
#include "solver/schedule.h"

namespace tradeoff {

std::string schedule_trajectory_view(const TriangularMdp& mdp, const Schedule& schedule);

}  // namespace tradeoff
