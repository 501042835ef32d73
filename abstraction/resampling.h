// Systematic resampling of the surviving particles back to N (DESIGN.md: every MDP state is
// represented by N particles). Equal weights: output m copies survivor floor((m + u) k / N),
// one uniform u per call, which keeps every survivor's expected copy count at N/k (unbiased).
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/belief_particles.h"

namespace tradeoff {

// Indices (into `survivors`) of the N resampled particles, in increasing order.
std::vector<std::uint32_t> systematic_indices(std::size_t survivors, std::size_t n, double u);

// Replaces `b`'s particles by N resampled copies of the slots in `survivors` (non-empty).
void resample(BeliefParticles& b, const std::vector<std::uint32_t>& survivors, std::size_t n,
              double u);

}  // namespace tradeoff
