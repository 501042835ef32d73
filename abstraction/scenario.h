// Scenario: everything a robot designer writes in scenario.yaml (format in
// docs/scenario-format.md), already validated and in SI units. Produced by load_scenario(), read
// by the abstraction and the closed-loop validation; it holds no derived quantities.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tradeoff {

enum class RobotModel { unicycle, linear2d, rover };
const char* robot_model_name(RobotModel m);

// How the abstraction keeps the extended filter's covariance (unicycle, rover): per particle,
// linearized at each particle's own estimate as the robot's filter is, or one matrix per belief
// propagated along the noise-free nominal (cheaper; the gain then differs from the robot's).
// For linear2d P does not depend on the state, and both are the same.
enum class CovarianceModel { per_particle, shared };
const char* covariance_model_name(CovarianceModel m);

// What the MDP's belief B~_i at s_i^i is: the nominal estimate with the true state around it
// drawn from N(0, Q_i) (DESIGN), or the on-chain: where the on-law from B~_{i-1} leaves its
// surviving particles, estimate errors, headings, speeds and covariances included.
enum class BeliefModel { nominal, on_chain };
const char* belief_model_name(BeliefModel m);

// The bounded abstraction (docs/semantics.md "Bounded window"): which states s_i^j of diagonal j
// are built. Beyond the window the off-law's survivors go to coll, so that long missions cost
// about n K beliefs instead of n^2 / 2, and the front is a bound on the full one.
struct AbstractionWindow {
  enum class Mode { full, offset, automatic };
  Mode mode = Mode::full;
  int max_offset = 0;     // offset: build s_i^j only for i - j <= max_offset (>= 1)
  double epsilon = 1e-3;  // automatic: stop a diagonal once its off-belief's surviving fraction < epsilon
};
// "full", "K" or "auto" (the spelling of `abstraction.window` and --window).
std::string window_text(const AbstractionWindow& w);

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

using Polygon = std::vector<Point2>;  // simple polygon, vertices in order, not closed

// One sensor as written (`sensors.odometry`, `sensors.localization`): z = H x + v at rate_hz, H
// the rows of the identity for the measured components (abstraction/measurement_model.h).
struct Sensor {
  double sigma = 0.0;   // noise std on every measured component (m for positions, m/s and rad for v, theta)
  double rate_hz = 0.0;
  std::vector<int> measures;            // measured state components, as written; empty: all of them
  std::vector<double> component_sigma;  // `sigma` as a list: one std per entry of `measures`
};

struct Workspace {
  double x_min_m = 0.0, x_max_m = 10.0, y_min_m = 0.0, y_max_m = 10.0;
  std::vector<Polygon> obstacles;
  std::vector<std::string> obstacle_names;
  Polygon target;
};

struct RoverLimits {
  double max_speed_mps = 0.5;
  double max_turn_rate_radps = 1.0;
  double max_accel_mps2 = 0.5;
  double footprint_length_m = 0.9;
  double footprint_width_m = 0.8;
};

struct ControllerParams {
  // Gains of the dynamic feedback linearization law, eq. (controller).
  double k1 = 1.0, k2 = 2.236, k3 = 1.0, k4 = 2.236;
  double v_min_mps = 0.05;  // the law divides by max(v, v_min) where it divides by v
  // linear2d: LQR weights of the waypoint regulator u = -K (x - x~_i) (state, control).
  double lqr_q = 1.0, lqr_r = 1.0;
  double eps_mean_m = 0.05;   // trigger: ||x_hat_pos - x~_i|| < eps_mean
  double eps_var = 1e-4;      // trigger: max |P - Q_i| < eps_var (units of P)
  double timeout_s = 60.0;    // an on-law still running after this ends anyway
  double reach_radius_m = 0.1;  // Delta t_i: nominal enters this disc around x~_i
};

// One localization module (docs/semantics.md "Several localization modules"): the sensors it
// switches on, fused into one measurement, and what booting and running it costs.
struct LocalizationModule {
  std::string name = "localization";  // an identifier; actions name it when there are several
  std::vector<std::string> sensor_names = {"localization"};  // keys of `sensors:` it switches on
  Sensor sensor;              // those sensors fused into one measurement
  double boot_time_s = 5.0;   // T_boot
  double boot_energy_j = 40.0;  // E_boot (spent at E_boot / T_boot while booting)
  double on_power_w = 8.0;    // P_on
};

struct Scenario {
  std::string name;
  std::string source_path;   // file it was read from
  std::string source_hash;   // hex digest of that file's bytes
  RobotModel model = RobotModel::unicycle;
  double dt_s = 0.0125;
  double sigma_w = 0.01;     // process noise: each step adds sigma_w sqrt(dt) xi
  Sensor odometry;  // measures while no localization module is on
  ControllerParams controller;
  RoverLimits rover;
  Workspace workspace;
  std::vector<double> initial_state;  // full state: unicycle/rover (x1, x2, v, theta), linear2d (x1, x2)
  std::vector<Point2> waypoints;      // x~_1 .. x~_n
  // `localization_module` (one) or `localization_modules` (a list): never empty.
  std::vector<LocalizationModule> modules;
  double base_power_w = 42.0;  // drawn all the time; localization adds its bracket on top
  std::uint64_t particles = 10000;
  std::uint64_t seed = 1;
  CovarianceModel covariance = CovarianceModel::per_particle;
  BeliefModel belief = BeliefModel::nominal;
  AbstractionWindow window;
  std::vector<std::string> objectives;  // names as in pareto.csv: E_energy, P_coll, P_targ, ...

  int state_dim() const { return model == RobotModel::linear2d ? 2 : 4; }
  int waypoint_count() const { return static_cast<int>(waypoints.size()); }
  int module_count() const { return static_cast<int>(modules.size()); }
  const LocalizationModule& module(int m) const { return modules.at(static_cast<std::size_t>(m)); }
  // The names the MDP carries: empty for one module (whose actions keep the paper's names).
  std::vector<std::string> mdp_module_names() const;
};

}  // namespace tradeoff
