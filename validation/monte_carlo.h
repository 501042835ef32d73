// The closed-loop Monte-Carlo validation of one schedule: R independent robots
// (simulate_robots, in blocks on the worker threads) with their own random streams, so the
// result is byte-identical for any thread count. Gives the empirical objectives with 95% intervals
// (Wilson for P_targ / P_coll, Student-t for the expected energies and duration) beside the
// schedule's values predicted on the MDP, and keeps the first runs' trajectories for figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "abstraction/simulation_setup.h"
#include "solver/objective.h"
#include "solver/prediction_error.h"
#include "solver/schedule.h"
#include "validation/closed_loop_robot.h"
#include "validation/confidence_interval.h"

namespace tradeoff {

struct MonteCarloOptions {
  std::uint64_t runs = 10000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::size_t recorded_runs = 100;  // trajectories kept for the figures (the first runs)
  // Trajectory decimation: one point per this much time (whole steps), or per 1/1000 of the
  // mission's nominal duration where that is longer (long missions).
  double record_interval_s = 0.25;
  bool show_progress = false;
  std::size_t max_memory_bytes = 0;  // refuse above this (--max-memory); 0: half of physical memory
};

struct ValidationResult {
  std::string name;           // e.g. "sigma_on"
  std::string schedule_file;  // as given (may be empty)
  std::uint64_t runs = 0;
  std::uint64_t seed = 0;
  ObjectiveValues predicted;  // the schedule evaluated on the MDP
  // The prediction's standard errors (solver/prediction_error.h); NaN where unknown. The caller
  // sets them beside `predicted`.
  ObjectiveValues predicted_se = ObjectiveValues::unknown();
  // The same schedule on a second, independently seeded MDP (`--held-out`): free of the selection
  // effect, since the schedule was not chosen on it (docs/uncertainty.md).
  std::optional<Prediction> held_out;
  // The robust guarantee of the schedule (NaN when unknown), and per objective whether the closed
  // loop's estimate respected it (P_targ at least the bound, the others at most).
  ObjectiveValues robust_bound = ObjectiveValues::unknown();
  bool robust_respected(Objective o) const;
  std::uint64_t targ_count = 0, coll_count = 0, timeouts = 0;
  Interval p_targ, p_coll, energy_j, energy_loc_j, duration_s;  // simulated, with 95% intervals
  std::vector<std::vector<TrajectoryPoint>> trajectories;
  // Per recorded run, 1 if it ended in a collision; its last trajectory point is then the first
  // position found in an obstacle or outside the workspace (the workspace figures mark it).
  std::vector<std::uint8_t> trajectory_collided;

  const Interval& simulated(Objective o) const;
  // Objectives (all five) whose prediction lies outside the simulated 95% interval.
  std::vector<Objective> outside_interval() const;
  // The verdict with both errors: prediction and simulation agree when
  // |predicted - simulated| <= z95 sqrt(se_predicted^2 + se_simulated^2), se_simulated being the
  // 95% interval's half-width / z95 (docs/uncertainty.md). Where the prediction's error is unknown
  // this falls back to the simulation's interval alone.
  bool consistent(Objective o) const;
  std::vector<Objective> inconsistent() const;
  // The same verdict for the held-out prediction; empty when there is none.
  std::vector<Objective> held_out_inconsistent() const;
};

// About the memory run_monte_carlo takes: per run its outcome and three per-run values (R x 72
// bytes), the kept trajectories (recorded runs x the longest run's points), a block of robots
// per thread. Throws InputError (field --runs) above options.max_memory_bytes.
std::size_t estimate_validation_memory_bytes(const Scenario& sc, const SimulationSetup& setup,
                                             const MonteCarloOptions& options);
void check_validation_memory(const Scenario& sc, const SimulationSetup& setup, const MonteCarloOptions& options);

// The verdict with both errors for one value (ValidationResult::consistent).
bool prediction_consistent(const Interval& simulated, double predicted, double predicted_se);

// Throws InputError if the schedule does not fit the scenario (waypoint count, an action not
// offered where the robot is), or (before allocating) above the memory cap.
ValidationResult run_monte_carlo(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                                 const ObjectiveValues& predicted, const MonteCarloOptions& options);

}  // namespace tradeoff
