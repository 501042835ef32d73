#include "abstraction/simulation_setup.h"

#include <cmath>
#include <stdexcept>

namespace tradeoff {

int period_steps(double rate_hz, double dt_s) {
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * dt_s))));
}

double robot_radius_m(const Scenario& sc) {
  if (sc.model != RobotModel::rover) return 0.0;
  return 0.5 * std::hypot(sc.rover.footprint_length_m, sc.rover.footprint_width_m);
}

SimulationSetup::SimulationSetup(const Scenario& sc)
    : dynamics(sc),
      collision(sc.workspace, robot_radius_m(sc)),
      sensors{measurement_model(sc.odometry, sc.model, period_steps(sc.odometry.rate_hz, sc.dt_s)),
              measurement_model(sc.localization, sc.model, period_steps(sc.localization.rate_hz, sc.dt_s))},
      simulator(dynamics, collision, sensors, sc.controller.eps_mean_m, sc.controller.eps_var,
                static_cast<int>(std::lround(sc.controller.timeout_s / sc.dt_s))),
      chain(compute_nominal_chain(sc, dynamics, sensors)),
      boot_steps(static_cast<int>(std::lround(sc.localization_module.boot_time_s / sc.dt_s))),
      waypoints(sc.waypoints) {}

LawPhase SimulationSetup::law_phase(int law) const {
  LawPhase ph;
  ph.law = law;
  const Point2 w = waypoints[static_cast<std::size_t>(law - 1)];
  ph.wx = w.x_m;
  ph.wy = w.y_m;
  ph.fixed_steps = chain.law(law).delta_steps;
  ph.q_target = &chain.law(law).q;
  return ph;
}

LawPhase SimulationSetup::on_phase(int i) const {
  LawPhase ph = law_phase(i + 1);
  ph.on_after_steps = 0;
  return ph;
}

bool SimulationSetup::offers_sbo(int i, int j) const { return i > j && chain.sbo_target(i, boot_steps) > 0; }

std::vector<LawPhase> SimulationSetup::sbo_phases(int i) const {
  const int m = chain.sbo_target(i, boot_steps);
  if (m <= i) throw std::logic_error("sbo_phases: the boot outlasts the last law");
  std::vector<LawPhase> phases;
  int boot_left = boot_steps;
  for (int k = i + 1; k <= m; ++k) {
    LawPhase ph = law_phase(k);
    ph.booting = true;
    if (k < m)
      boot_left -= ph.fixed_steps;
    else
      ph.on_after_steps = boot_left;
    phases.push_back(ph);
  }
  return phases;
}

}  // namespace tradeoff
