// Scenario texts for tests: a small valid scenario whose pieces a test can replace, so each bad
// input case changes exactly one thing.
#pragma once

#include <map>
#include <string>

namespace tradeoff::testing {

// Keys: model, dt, sigma_w, odometry, localization, controller, workspace, trajectory, module,
// power, abstraction, objectives, extra (appended verbatim).
inline std::string scenario_yaml(std::map<std::string, std::string> over = {}) {
  std::map<std::string, std::string> d = {
      {"model", "unicycle"},
      {"dt", "0.03125"},
      {"sigma_w", "0.01"},
      {"odometry", "{sigma: 0.2, rate_hz: 16}"},
      {"localization", "{sigma: 0.03, rate_hz: 16}"},
      {"controller", "{eps_mean_m: 0.05, eps_var: 1.0e-4, timeout_s: 60, reach_radius_m: 0.1}"},
      {"obstacles", "[{name: block, polygon: [[2.8, 1.3], [3.7, 1.3], [3.7, 2.15], [2.8, 2.15]]}]"},
      {"target", "[[3.6, 2.6], [4.4, 2.6], [4.4, 3.4], [3.6, 3.4]]"},
      {"initial_state", "[1.0, 1.0, 0.0, 0.0]"},
      {"waypoints", "[[2.0, 1.6], [3.0, 2.4], [4.0, 3.0]]"},
      {"module", "{boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}"},
      {"power", "{base_w: 42.0}"},
      {"abstraction", "{particles: 200, seed: 3}"},
      {"objectives", "[P_targ, P_coll, E_energy]"},
      {"extra", ""},
  };
  for (auto& [k, v] : over) d[k] = v;
  return "name: fixture\n"
         "model: " + d["model"] + "\n"
         "dt_s: " + d["dt"] + "\n"
         "process_noise:\n  sigma_w: " + d["sigma_w"] + "\n"
         "sensors:\n  odometry: " + d["odometry"] + "\n  localization: " + d["localization"] + "\n"
         "controller: " + d["controller"] + "\n"
         "workspace:\n  bounds: {x_min_m: 0, x_max_m: 10, y_min_m: 0, y_max_m: 10}\n"
         "  obstacles: " + d["obstacles"] + "\n"
         "  target: " + d["target"] + "\n"
         "trajectory:\n  initial_state: " + d["initial_state"] + "\n  waypoints: " + d["waypoints"] + "\n"
         "localization_module: " + d["module"] + "\n"
         "power: " + d["power"] + "\n"
         "abstraction: " + d["abstraction"] + "\n"
         "objectives: " + d["objectives"] + "\n" + d["extra"];
}

// A robot starting at 1 m/s toward a wall 0.02 m ahead (x1 = 1.02 m): with the noise set to zero
// after loading, it is inside the wall after its first Euler step (x1 = 1.03125 m at dt = 1/32 s).
inline std::string wall_ahead_yaml() {
  return scenario_yaml({{"obstacles", "[{polygon: [[1.02, 0.5], [1.5, 0.5], [1.5, 1.5], [1.02, 1.5]]}]"},
                        {"initial_state", "[1.0, 1.0, 1.0, 0.0]"},
                        {"waypoints", "[[2.0, 1.0], [3.0, 2.4], [4.0, 3.0]]"},
                        {"abstraction", "{particles: 16, seed: 1}"}});
}

}  // namespace tradeoff::testing
