#include "abstraction/simulation_setup.h"

#include <cmath>
#include <stdexcept>

#include "abstraction/measurement_model.h"

namespace tradeoff {

int period_steps(double rate_hz, double dt_s) {
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * dt_s))));
}

double robot_radius_m(const Scenario& sc) {
  if (sc.model != RobotModel::rover) return 0.0;
  return 0.5 * std::hypot(sc.rover.footprint_length_m, sc.rover.footprint_width_m);
}

namespace {

SensorTiming module_timing(const Scenario& sc, const LocalizationModule& m) {
  return SensorTiming{measurement_model(sc.odometry, sc.model, period_steps(sc.odometry.rate_hz, sc.dt_s)),
                      measurement_model(m.sensor, sc.model, period_steps(m.sensor.rate_hz, sc.dt_s))};
}

int timeout_steps(const Scenario& sc) { return static_cast<int>(std::lround(sc.controller.timeout_s / sc.dt_s)); }

}  // namespace

SimulationSetup::SimulationSetup(const Scenario& sc)
    : dynamics(sc),
      collision(sc.workspace, robot_radius_m(sc)),
      sensors(module_timing(sc, sc.module(0))),
      simulator(dynamics, collision, sensors, sc.controller.eps_mean_m, sc.controller.eps_var, timeout_steps(sc)),
      chain(compute_nominal_chain(sc, dynamics, sensors)),
      boot_steps(static_cast<int>(std::lround(sc.module(0).boot_time_s / sc.dt_s))),
      waypoints(sc.waypoints) {
  module_boot_steps_.push_back(boot_steps);
  for (int m = 1; m < sc.module_count(); ++m) {
    module_sensors_.push_back(module_timing(sc, sc.module(m)));
    module_boot_steps_.push_back(static_cast<int>(std::lround(sc.module(m).boot_time_s / sc.dt_s)));
  }
  // After the sensors vector is complete: each simulator keeps a copy of its timing.
  for (std::size_t k = 0; k < module_sensors_.size(); ++k) {
    const SensorTiming& t = module_sensors_[k];
    module_simulators_.push_back(std::make_unique<LawSimulator>(dynamics, collision, t, sc.controller.eps_mean_m,
                                                                sc.controller.eps_var, timeout_steps(sc)));
    module_chains_.push_back(compute_nominal_chain(sc, dynamics, t, static_cast<int>(k) + 1));
  }
}

const LawSimulator& SimulationSetup::simulator_for(int module) const {
  return module == 0 ? simulator : *module_simulators_.at(static_cast<std::size_t>(module - 1));
}

const NominalChain& SimulationSetup::chain_for(int module) const {
  return module == 0 ? chain : module_chains_.at(static_cast<std::size_t>(module - 1));
}

LawPhase SimulationSetup::law_phase(int law, int module) const {
  LawPhase ph;
  ph.law = law;
  const Point2 w = waypoints[static_cast<std::size_t>(law - 1)];
  ph.wx = w.x_m;
  ph.wy = w.y_m;
  ph.fixed_steps = chain.law(law).delta_steps;
  ph.q_target = &chain_for(module).law(law).q;
  return ph;
}

LawPhase SimulationSetup::on_phase(int i, int module) const {
  LawPhase ph = law_phase(i + 1, module);
  ph.on_after_steps = 0;
  return ph;
}

bool SimulationSetup::offers_sbo(int i, int j, int module) const {
  return i > j && chain.sbo_target(i, boot_steps_for(module)) > 0;
}

std::vector<LawPhase> SimulationSetup::sbo_phases(int i, int module) const {
  const int boot = boot_steps_for(module);
  const int m = chain.sbo_target(i, boot);
  if (m <= i) throw std::logic_error("sbo_phases: the boot outlasts the last law");
  std::vector<LawPhase> phases;
  int boot_left = boot;
  for (int k = i + 1; k <= m; ++k) {
    LawPhase ph = law_phase(k, module);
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
