// The paper's two reference schedules on a triangular MDP, as deterministic choices per state:
// sigma_on keeps localization on (`on` at every s_i^i; at the s_i^j, j < i, that it never
// reaches, `sbo` where offered, else `off`), sigma_off never uses it after the start (`off`
// wherever offered). Both take `end` at s_n^j and `stay` in the absorbing states. With several
// localization modules there is one sigma_on per module ("sigma_on:NAME"): that module on all
// the way, on:NAME at s_0^0 and sbo:NAME where it boots.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

// Throw std::invalid_argument for a general (non-triangular) MDP, or a module out of range.
std::vector<std::uint8_t> sigma_on_choices(const TriangularMdp& mdp, int module = 0);
std::vector<std::uint8_t> sigma_off_choices(const TriangularMdp& mdp);
// "sigma_on" for a one-module MDP, "sigma_on:NAME" for module `module` of two or more.
std::string sigma_on_name(const TriangularMdp& mdp, int module = 0);

}  // namespace tradeoff
