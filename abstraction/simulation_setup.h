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

  RobotDynamics dynamics;
  CollisionMap collision;
  SensorTiming sensors;
  LawSimulator simulator;
  NominalChain chain;
  int boot_steps;  // T_boot / dt
  std::vector<Point2> waypoints;  // x~_1 .. x~_n
};

}  // namespace tradeoff
