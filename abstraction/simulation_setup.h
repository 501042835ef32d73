// SimulationSetup: everything derived once from a Scenario that the particle abstraction and
// the closed-loop validation both need — dynamics, collision map, sensor timing in steps, the
// law simulator and the nominal chain (Delta t_i, B~_i, Q_i). Immutable; share it across threads.
#pragma once

#include <memory>
#include <vector>

#include "abstraction/collision_map.h"
#include "abstraction/law_simulator.h"
#include "abstraction/nominal_chain.h"
#include "abstraction/robot_dynamics.h"
#include "abstraction/scenario.h"

namespace tradeoff {

// Integration steps of one sensor period (rounded; the loader guarantees dt < period).
int period_steps(double rate_hz, double dt_s);

// Radius of the disc the collision check uses: the footprint's circumradius for the rover,
// 0 (a point robot) otherwise.
double robot_radius_m(const Scenario& scenario);

struct SimulationSetup {
  explicit SimulationSetup(const Scenario& scenario);
  SimulationSetup(const SimulationSetup&) = delete;
  SimulationSetup& operator=(const SimulationSetup&) = delete;

  // Law `law` (1..n) as the kernel runs it: toward x~_law for its nominal Delta t, with Q_law of
  // `module` for the trigger; localization off (callers set on_after_steps and booting).
  LawPhase law_phase(int law, int module = 0) const;

  // The on-law at s_i^{i,m}: law i+1 with `module` on from its first step until the trigger.
  LawPhase on_phase(int i, int module = 0) const;

  // Whether s_i^j offers sbo with `module`: off the diagonal, and only if the module finishes
  // booting before the last law ends (NominalChain::sbo_target with the module's boot).
  bool offers_sbo(int i, int j, int module = 0) const;

  // The laws of the sbo at s_i^j with `module` as the kernel runs them: i+1 .. m, booting
  // throughout, the last one with the module on after what is left of the boot. The
  // abstraction and the validation both run these, so the boot's timing is written once.
  std::vector<LawPhase> sbo_phases(int i, int module = 0) const;

  // Per module: the simulator whose localization is that module's sensors, its nominal chain
  // (B~_i^m and Q_i^m; Delta t_i is module 0's for every module) and its boot in steps.
  int modules() const { return static_cast<int>(module_boot_steps_.size()); }
  const LawSimulator& simulator_for(int module) const;
  const NominalChain& chain_for(int module) const;
  int boot_steps_for(int module) const {
    return module == 0 ? boot_steps : module_boot_steps_.at(static_cast<std::size_t>(module));
  }

  RobotDynamics dynamics;
  CollisionMap collision;
  SensorTiming sensors;  // module 0's localization
  LawSimulator simulator;  // module 0's
  // Module 0's chain: Delta t_i of every law (the time-triggered laws do not depend on the
  // module), and B~_i, Q_i of module 0.
  NominalChain chain;
  int boot_steps;  // module 0's T_boot / dt
  std::vector<Point2> waypoints;  // x~_1 .. x~_n

 private:
  std::vector<SensorTiming> module_sensors_;  // modules 1..K-1 (module 0's is `sensors`)
  std::vector<std::unique_ptr<LawSimulator>> module_simulators_;  // modules 1..K-1
  std::vector<NominalChain> module_chains_;                      // modules 1..K-1
  std::vector<int> module_boot_steps_;  // modules 0..K-1 (entry 0 unused: `boot_steps`)
};

}  // namespace tradeoff
