// Robots of the closed-loop Monte-Carlo validation (DESIGN.md "Outputs a user gets"): the real
// continuous system — true dynamics, sensors, each robot's own Kalman filter (the extended one
// linearized at its own estimate), the controllers and the localization module booting in real
// time — driven by a randomized schedule pi(a | s_i^j) drawn at each decision point. Unlike the
// abstraction there is no resampling and no belief reset: each state carries on across laws.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/scenario.h"
#include "abstraction/simulation_setup.h"
#include "solver/schedule.h"

namespace tradeoff {

enum class LocalizationStatus : std::uint8_t { off = 0, booting = 1, on = 2 };
const char* localization_status_name(LocalizationStatus s);  // "off", "booting", "on"

struct TrajectoryPoint {
  double time_s;
  double x_m, y_m;  // true position
  LocalizationStatus status;
  std::uint8_t module = 0;  // the module on or booting (0 with one module, and while off)
};

struct RobotOutcome {
  bool reached_target = false;  // final true position inside the target polygon
  bool collided = false;
  // Integer step counts, so energies are exact multiples of the per-step costs.
  std::uint64_t steps_total = 0, steps_boot = 0, steps_on = 0;
  std::uint32_t timeouts = 0;  // on-laws that ended at timeout_s instead of their trigger
  int final_i = 0, final_j = 0, final_m = 0;  // last decision state reached (before coll / end)
  // With two or more modules, steps_boot and steps_on split by module (empty with one: all of
  // them are module 0's), so that each is charged its own module's power.
  std::vector<std::uint64_t> module_steps_boot, module_steps_on;

  double duration_s(const Scenario& sc) const;
  double energy_loc_j(const Scenario& sc) const;  // eq. (eloc): E_boot / T_boot booting, P_on on
  double energy_j(const Scenario& sc) const;      // base power all the time plus the bracket
};

// Stream codes of the validation, distinct from the abstraction's (which are < 32). The noise of
// the action taken at decision point i is the stream (seed, 0, i, code) at particle = run index
// and step = the action's own step count; a robot passes each i at most once, so every robot
// has its own numbers, whatever block it is simulated in.
inline constexpr std::uint32_t kValidationProcessCode = 32;
inline constexpr std::uint32_t kValidationMeasurementCode = 33;
inline constexpr std::uint32_t kValidationActionCode = 34;

// The largest run index + 1: the run index is a 32-bit word of the random counter.
inline constexpr std::uint64_t kMaxValidationRuns = 0x100000000ull;

// Simulates robots first_run .. first_run + count - 1 under `schedule` (which must have the
// scenario's waypoint count) as one block: decision point by decision point, the robots at the
// same s_i^j and sensor phase that draw the same action run that action together in the
// particle kernel's lanes. A robot's outcome depends only on (seed, its run index), not on the
// block. `traces`, if given, receives for the block's first traces->size() robots the true
// position and module status every `decimation` steps plus the first and the last point.
// Thread-safe: `setup` is only read.
std::vector<RobotOutcome> simulate_robots(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                                          std::uint64_t seed, std::uint64_t first_run, std::size_t count,
                                          std::vector<std::vector<TrajectoryPoint>>* traces = nullptr,
                                          int decimation = 1);

// One robot: simulate_robots with a block of one.
RobotOutcome simulate_robot(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                            std::uint64_t seed, std::uint64_t run_index,
                            std::vector<TrajectoryPoint>* trace = nullptr, int decimation = 1);

// The choice pi(. | s_i^{j,m}) gives to the uniform u in (0, 1]: the first choice (in the
// schedule's column order) whose cumulative probability reaches u. Throws InputError if the
// distribution is all zero.
ScheduleChoice draw_choice(const Schedule& schedule, int i, int j, int m, double u);
// The same for a one-module schedule.
Action draw_action(const Schedule& schedule, int i, int j, double u);

}  // namespace tradeoff
