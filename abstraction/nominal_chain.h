// NominalChain: the noise-free closed loop with localization on, chained law after law from
// x~_0 (DESIGN.md). It fixes everything the abstraction treats as deterministic: Delta t_i (steps
// until the nominal enters the reach disc of x~_i), the estimate of B~_i (where law i's trigger
// fires) and Q_i (steady-state covariance under localization on, linearized there).
#pragma once

#include <array>
#include <vector>

#include "abstraction/law_simulator.h"
#include "abstraction/scenario.h"

namespace tradeoff {

struct NominalLaw {
  int delta_steps = 0;                       // Delta t_i / dt
  int trigger_steps = 0;                     // steps of the noise-free on-loop until the trigger
  std::array<double, kMaxStateDim> belief_mean{};  // estimate of B~_i
  Cov q;                                     // Q_i
};

struct NominalChain {
  std::array<double, kMaxStateDim> initial{};  // x~_0
  std::vector<NominalLaw> laws;                // laws[i-1] is law i
  double dt_s = 0.0;

  const NominalLaw& law(int i) const { return laws.at(static_cast<std::size_t>(i - 1)); }
  // Smallest m > i with sum_{k=i+1..m} delta_steps > boot_steps, or -1 if there is none.
  int sbo_target(int i, int boot_steps) const;
};

// Throws InputError (field = waypoints[k]) when a law never reaches its waypoint or never
// triggers within the timeout.
NominalChain compute_nominal_chain(const Scenario& scenario, const RobotDynamics& dynamics,
                                   const SensorTiming& sensors, int module = 0);

}  // namespace tradeoff
