#include "abstraction/nominal_chain.h"

#include <cmath>

#include "abstraction/kalman_filter.h"
#include "common/input_error.h"

namespace tradeoff {

int NominalChain::sbo_target(int i, int boot_steps) const {
  long long sum = 0;
  for (int m = i + 1; m <= static_cast<int>(laws.size()); ++m) {
    sum += law(m).delta_steps;
    if (sum > boot_steps) return m;
  }
  return -1;
}

namespace {

// Q(x) must be a fixed point: B~_i carries all of it (its particles' covariance, and the spread
// of their true states). A component the localization's measurements leave undetectable at the
// linearization (a random walk that nothing measures and that moves nothing measured, e.g. the
// heading of a position-only sensor at rest) keeps growing, and its on-law could never settle:
// refused, naming the components. Only a partial H can do this; a full one measures them all.
void require_converged(const Scenario& sc, int module, const Cov& q, const Cov& F, const Cov& Qd,
                       const MeasurementModel& loc, const std::string& law_name) {
  if (loc.measured_count() == loc.dim) return;
  const Cov change = riccati_change(q, F, Qd, loc);
  const std::vector<std::string>& names = state_component_names(sc.model);
  std::string diverging;
  for (int k = 0; k < loc.dim; ++k)
    if (!(std::abs(change(k, k)) <= 1e-9 * (1.0 + std::abs(q(k, k)))))
      diverging += (diverging.empty() ? "" : ", ") + names[static_cast<std::size_t>(k)];
  if (diverging.empty()) return;
  std::string measured;
  for (int k = 0; k < loc.dim; ++k)
    if (loc.measures(k)) measured += (measured.empty() ? "" : ", ") + names[static_cast<std::size_t>(k)];
  // The field to change: the module's one sensor's `measures`, or its list of sensors.
  const LocalizationModule& m = sc.module(module);
  const std::string field = m.sensor_names.size() == 1 ? "sensors." + m.sensor_names.front() + ".measures"
                                                       : "localization_modules[" + std::to_string(module) + "].sensors";
  const std::string on = sc.module_count() > 1 ? "with module " + m.name + " on" : "with localization on";
  throw InputError(sc.source_path, 0, field,
                   law_name + ": " + on + ", the filter's variance of " + diverging +
                       " grows without bound (the measured [" + measured +
                       "] leave it unobservable where the law would trigger), so its covariance has no "
                       "steady state Q_i and the on-law could never settle; expected " + diverging + " added to " +
                       (m.sensor_names.size() == 1 ? field : "the measures of a sensor in " + field));
}

}  // namespace

NominalChain compute_nominal_chain(const Scenario& sc, const RobotDynamics& dyn,
                                   const SensorTiming& sensors, int module) {
  NominalChain chain;
  chain.dt_s = sc.dt_s;
  const int n = dyn.dim();
  for (int d = 0; d < n; ++d) chain.initial[d] = sc.initial_state[static_cast<std::size_t>(d)];
  const Cov Qd = dyn.process_covariance();
  const int timeout_steps = static_cast<int>(std::lround(sc.controller.timeout_s / sc.dt_s));
  const double reach2 = sc.controller.reach_radius_m * sc.controller.reach_radius_m;
  const double eps2 = sc.controller.eps_mean_m * sc.controller.eps_mean_m;
  const double workspace2 = std::pow(sc.workspace.x_max_m - sc.workspace.x_min_m, 2) +
                            std::pow(sc.workspace.y_max_m - sc.workspace.y_min_m, 2);
  // Q is constant for the linear system; for the unicycle it depends on where it is linearized.
  const bool linear = sc.model == RobotModel::linear2d;
  Cov q_linear;
  if (linear) {
    q_linear = steady_state_covariance(dyn.transition_jacobian(chain.initial.data()), Qd, sensors.localization);
    if (!q_linear.allFinite())
      throw InputError(sc.source_path, 0, "process_noise.sigma_w",
                       "the steady-state covariance with localization on is not finite; expected a smaller "
                       "process_noise.sigma_w (or sensors.localization.sigma)");
    require_converged(sc, module, q_linear, dyn.transition_jacobian(chain.initial.data()), Qd, sensors.localization,
                      "the linear robot");
  }

  std::array<double, kMaxStateDim> x = chain.initial;
  Cov P = Cov::Zero(n, n);  // s_0^0: the initial state is known exactly
  int since_measurement = 0;
  double u[kMaxStateDim];
  for (int i = 1; i <= sc.waypoint_count(); ++i) {
    const Point2 w = sc.waypoints[static_cast<std::size_t>(i - 1)];
    NominalLaw law;
    int reach_step = -1, trigger_step = -1;
    // Waypoint i is x~_i, the YAML list's entry i - 1 (docs/scenario-format.md, "Waypoint numbers").
    const std::string law_name = "law " + std::to_string(i) + " (toward waypoint " + std::to_string(i) +
                                 ", trajectory.waypoints[" + std::to_string(i - 1) + "])";
    for (int t = 0; t < 4 * timeout_steps && (reach_step < 0 || trigger_step < 0); ++t) {
      covariance_predict(P, dyn.transition_jacobian(x.data()), Qd);
      dyn.control(x.data(), w.x_m, w.y_m, u);
      dyn.predict(x.data(), u);
      // Non-finite numbers would make every later comparison false and the work unbounded; a
      // position variance beyond the workspace's size means the noise swamps the model.
      if (!P.allFinite() || P(0, 0) > workspace2 || P(1, 1) > workspace2)
        throw InputError(sc.source_path, 0, "process_noise.sigma_w",
                         law_name + ": the filter's position variance exceeds the workspace's size (squared) after " + std::to_string(t + 1) +
                             " steps; expected a smaller process_noise.sigma_w (or sensor sigmas)");
      for (int d = 0; d < n; ++d)
        if (!std::isfinite(x[static_cast<std::size_t>(d)]))
          throw InputError(sc.source_path, 0, "controller",
                           law_name + ": the noise-free closed loop's state is no longer finite after " +
                               std::to_string(t + 1) + " steps; expected controller gains, v_min_mps and dt_s "
                               "that keep the closed loop stable");
      const double dx = x[0] - w.x_m, dy = x[1] - w.y_m, d2 = dx * dx + dy * dy;
      if (reach_step < 0 && d2 < reach2) reach_step = t + 1;
      if (++since_measurement >= sensors.localization.period_steps) {
        since_measurement = 0;
        covariance_update(P, sensors.localization);
        if (trigger_step < 0 && d2 < eps2 && t + 1 <= timeout_steps) {
          const Cov q = linear ? q_linear
                               : steady_state_covariance(dyn.transition_jacobian(x.data()), Qd, sensors.localization);
          if (!q.allFinite())
            throw InputError(sc.source_path, 0, "process_noise.sigma_w",
                             law_name + ": the steady-state covariance with localization on is not finite; "
                             "expected a smaller process_noise.sigma_w (or sensors.localization.sigma)");
          if (!linear) require_converged(sc, module, q, dyn.transition_jacobian(x.data()), Qd, sensors.localization, law_name);
          // The trigger compares the block of the measured components (all of P when H = I).
          if (measured_block_deviation(P, q, sensors.localization) < sc.controller.eps_var) {
            trigger_step = t + 1;
            law.belief_mean = x;
            law.q = q;
          }
        }
      }
    }
    const std::string field = "trajectory.waypoints[" + std::to_string(i - 1) + "]";
    if (reach_step < 0)
      throw InputError(sc.source_path, 0, field,
                       "waypoint " + std::to_string(i) + ": the noise-free closed loop of law " + std::to_string(i) +
                           " never enters the reach disc (controller.reach_radius_m) around it; expected a "
                           "reachable waypoint");
    if (trigger_step < 0)
      throw InputError(sc.source_path, 0, field,
                       "waypoint " + std::to_string(i) + ": the noise-free closed loop of law " + std::to_string(i) +
                           " does not trigger within controller.timeout_s with localization on; "
                           "expected eps_mean_m/eps_var loose enough or a longer timeout");
    law.delta_steps = reach_step;
    law.trigger_steps = trigger_step;
    // The chain continues from B~_i: the state where the trigger fired, with P = Q_i.
    x = law.belief_mean;
    P = law.q;
    since_measurement = 0;
    chain.laws.push_back(law);
  }
  return chain;
}

}  // namespace tradeoff
