// The particle kernel's entry points, one per instruction set it is compiled for: each runs one
// law for at most kTileParticles particles (LawSimulator::run's contract, for one tile of lanes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "abstraction/law_simulator.h"

namespace tradeoff {

// Particles simulated together through a whole law. Every tile ends with a tail of a few
// particles running alone in one vector and paying the whole step's fixed cost (a dozen passes),
// so fewer, larger tiles are faster, as long as their arrays (about 250 bytes per particle, 256 kB
// here) stay in the core's L2 cache. Measured on unicycle-winding at 10^4 particles with AVX2:
// 128 took 80.6 s, 1024 75.3 s, 4096 80.0 s and one tile 82.8 s.
constexpr std::size_t kTileParticles = 1024;

#define TRADEOFF_DECLARE_LAW_KERNEL(ns)                                                              \
  namespace ns {                                                                                     \
  std::uint64_t run_law_tile(const LawSimulator& sim, BeliefParticles& b, const LawPhase& phase,     \
                             const RandomStream& process_noise, const RandomStream& measurement_noise, \
                             std::uint64_t& step_counter, std::vector<std::uint32_t>& active,        \
                             ParticleLedger& ledger, std::uint64_t* timeouts, StepObserver* observer, \
                             NominalPath& nominal_path);                                             \
  }
TRADEOFF_DECLARE_LAW_KERNEL(kernel_generic)
TRADEOFF_DECLARE_LAW_KERNEL(kernel_avx2)
TRADEOFF_DECLARE_LAW_KERNEL(kernel_avx512)
#undef TRADEOFF_DECLARE_LAW_KERNEL

}  // namespace tradeoff
