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

NominalChain compute_nominal_chain(const Scenario& sc, const RobotDynamics& dyn,
                                   const SensorTiming& sensors) {
  NominalChain chain;
  chain.dt_s = sc.dt_s;
  const int n = dyn.dim();
  for (int d = 0; d < n; ++d) chain.initial[d] = sc.initial_state[static_cast<std::size_t>(d)];
  const Cov Qd = dyn.process_covariance();
  const int timeout_steps = static_cast<int>(std::lround(sc.controller.timeout_s / sc.dt_s));
  const double reach2 = sc.controller.reach_radius_m * sc.controller.reach_radius_m;
  const double eps2 = sc.controller.eps_mean_m * sc.controller.eps_mean_m;
  // Q is constant for the linear system; for the unicycle it depends on where it is linearized.
  const bool linear = sc.model == RobotModel::linear2d;
  Cov q_linear;
  if (linear)
    q_linear = steady_state_covariance(dyn.transition_jacobian(chain.initial.data()), Qd,
                                       sensors.sigma_localization, sensors.localization_steps);

  std::array<double, kMaxStateDim> x = chain.initial;
  Cov P = Cov::Zero(n, n);  // s_0^0: the initial state is known exactly
  int since_measurement = 0;
  double u[kMaxStateDim];
  for (int i = 1; i <= sc.waypoint_count(); ++i) {
    const Point2 w = sc.waypoints[static_cast<std::size_t>(i - 1)];
    NominalLaw law;
    int reach_step = -1, trigger_step = -1;
    for (int t = 0; t < 4 * timeout_steps && (reach_step < 0 || trigger_step < 0); ++t) {
      covariance_predict(P, dyn.transition_jacobian(x.data()), Qd);
      dyn.control(x.data(), w.x_m, w.y_m, u);
      dyn.predict(x.data(), u);
      const double dx = x[0] - w.x_m, dy = x[1] - w.y_m, d2 = dx * dx + dy * dy;
      if (reach_step < 0 && d2 < reach2) reach_step = t + 1;
      if (++since_measurement >= sensors.localization_steps) {
        since_measurement = 0;
        covariance_update(P, sensors.sigma_localization);
        if (trigger_step < 0 && d2 < eps2 && t + 1 <= timeout_steps) {
          const Cov q = linear ? q_linear
                               : steady_state_covariance(dyn.transition_jacobian(x.data()), Qd,
                                                         sensors.sigma_localization,
                                                         sensors.localization_steps);
          if ((P - q).cwiseAbs().maxCoeff() < sc.controller.eps_var) {
            trigger_step = t + 1;
            law.belief_mean = x;
            law.q = q;
          }
        }
      }
    }
    const std::string field = "waypoints[" + std::to_string(i - 1) + "]";
    if (reach_step < 0)
      throw InputError(sc.source_path, 0, field,
                       "the noise-free closed loop of law " + std::to_string(i) +
                           " never enters the reach disc (controller.reach_radius_m) around this "
                           "waypoint; expected a reachable waypoint");
    if (trigger_step < 0)
      throw InputError(sc.source_path, 0, field,
                       "the noise-free closed loop of law " + std::to_string(i) +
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
