// The paper's two reference schedules on a triangular MDP, as deterministic choices per state:
// sigma_on keeps localization on (`on` at every s_i^i; at the s_i^j, j < i, that it never
// reaches, `sbo` where offered, else `off`), sigma_off never uses it after the start (`off`
// wherever offered). Both take `end` at s_n^j and `stay` in the absorbing states.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

// Throw std::invalid_argument for a general (non-triangular) MDP.
std::vector<std::uint8_t> sigma_on_choices(const TriangularMdp& mdp);
std::vector<std::uint8_t> sigma_off_choices(const TriangularMdp& mdp);

}  // namespace tradeoff
