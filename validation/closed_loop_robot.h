// One robot of the closed-loop Monte-Carlo validation (DESIGN.md "Outputs a user gets"): the
// real continuous system — true dynamics, sensors, its own extended Kalman filter linearized
// at its own estimate, the controllers and the localization module booting in real time —
// driven by a randomized schedule pi(a | s_i^j) drawn at each decision point. Unlike the
// abstraction there is no resampling and no belief reset: the state carries on across laws.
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
};

struct RobotOutcome {
  bool reached_target = false;  // final true position inside the target polygon
  bool collided = false;
  // Integer step counts, so energies are exact multiples of the per-step costs.
  std::uint64_t steps_total = 0, steps_boot = 0, steps_on = 0;
  std::uint32_t timeouts = 0;  // on-laws that ended at timeout_s instead of their trigger
  int final_i = 0, final_j = 0;  // last decision state reached (before coll / end)

  double duration_s(const Scenario& sc) const;
  double energy_loc_j(const Scenario& sc) const;  // eq. (eloc): E_boot / T_boot booting, P_on on
  double energy_j(const Scenario& sc) const;      // base power all the time plus the bracket
};

// Stream codes of the validation: distinct from the abstraction's (which are < 32), and the
// run index goes into the (j, i) words of the key, so every robot has its own streams.
inline constexpr std::uint32_t kValidationProcessCode = 32;
inline constexpr std::uint32_t kValidationMeasurementCode = 33;
inline constexpr std::uint32_t kValidationActionCode = 34;

// Simulates robot `run_index` under `schedule` (which must have the scenario's waypoint count).
// `trace`, if given, receives the true position and module status every `decimation` steps
// plus the first and the last point. Thread-safe: `setup` is only read.
RobotOutcome simulate_robot(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                            std::uint64_t seed, std::uint64_t run_index,
                            std::vector<TrajectoryPoint>* trace = nullptr, int decimation = 1);

// The action pi(. | s_i^j) gives to the uniform u in (0, 1]: the first action (in
// Schedule::kActions order) whose cumulative probability reaches u. Throws InputError if the
// distribution is all zero.
Action draw_action(const Schedule& schedule, int i, int j, double u);

}  // namespace tradeoff
