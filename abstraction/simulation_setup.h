// SimulationSetup: everything derived once from a Scenario that the particle abstraction and
// the closed-loop validation both need — dynamics, collision map, sensor timing in steps, the
// law simulator and the nominal chain (Delta t_i, B~_i, Q_i). Immutable; share it across threads.
#pragma once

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

  // Law `law` (1..n) as the kernel runs it: toward x~_law for its nominal Delta t, with Q_law for
  // the trigger; localization off (callers set on_after_steps and booting).
  LawPhase law_phase(int law) const;

  // The on-law at s_i^i: law i+1 with localization on from its first step until the trigger.
  LawPhase on_phase(int i) const;

  // Whether s_i^j offers sbo: off the diagonal, and only if the module finishes booting before
  // the last law ends (NominalChain::sbo_target).
  bool offers_sbo(int i, int j) const;

  // The laws of the sbo at s_i^j as the kernel runs them: i+1 .. m, booting throughout, the last
  // one with localization on after what is left of the boot. The abstraction and the validation
  // both run these, so the boot's timing is written once.
  std::vector<LawPhase> sbo_phases(int i) const;

  RobotDynamics dynamics;
  CollisionMap collision;
  SensorTiming sensors;
  LawSimulator simulator;
  NominalChain chain;
  int boot_steps;  // T_boot / dt
  std::vector<Point2> waypoints;  // x~_1 .. x~_n
};

}  // namespace tradeoff
