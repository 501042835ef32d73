// MeasurementModel: what one sensor gives the Kalman filter: the state components it measures
// (z = H x + v, H the rows of I for those components), the noise std of each (R = diag(sigma_k^2))
// and its period in integration steps. Built from a scenario's Sensor (abstraction/scenario.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "abstraction/robot_dynamics.h"
#include "abstraction/scenario.h"

namespace tradeoff {

struct MeasurementModel {
  int dim = 0;                                  // the state's dimension (2 or 4)
  std::array<bool, kMaxStateDim> measured{};    // component k is measured (k < dim)
  std::array<double, kMaxStateDim> sigma{};     // its noise std (m, m/s, rad); 0 where not measured
  int period_steps = 1;                         // one measurement every period_steps steps

  bool measures(int k) const { return k < dim && measured[static_cast<std::size_t>(k)]; }
  int measured_count() const;
  // Every component measured with one std (H = I, R = sigma^2 I): the filter's original form,
  // which the particle kernel runs on its own path.
  bool is_full_uniform() const;
};

// Every component of a dim-dimensional state, with the same std.
MeasurementModel full_measurement(int dim, double sigma, int period_steps);

// The model of a loaded sensor of a `model` robot, measuring every period_steps steps.
MeasurementModel measurement_model(const Sensor& sensor, RobotModel model, int period_steps);

// The state's component names as `measures:` spells them: x1, x2, v, theta (unicycle, rover)
// or x1, x2 (linear2d).
const std::vector<std::string>& state_component_names(RobotModel model);
// "x1, x2, v, theta"
std::string component_list_text(RobotModel model);

// One model for several independent sensors measuring at the same period: a component measured
// by sensors of std a and b is one measurement of std (a^-2 + b^-2)^-1/2 (exact for the Kalman
// update: the information adds), one measured by a single sensor keeps its std. Sensors of
// different periods would not measure at the same steps: refused with an InputError naming
// `fields` (the sensors' YAML paths, one per model) in `source`. An exact sensor (std 0) makes
// the fused std 0.
MeasurementModel fuse_measurement_models(const std::vector<MeasurementModel>& models,
                                         const std::vector<std::string>& fields, const std::string& source);

// max |P(r, c) - Q(r, c)| over the entries whose row and column are both measured: what the
// on-law trigger compares (docs/semantics.md, "One integration step", step 7). Every entry when
// the model measures every component.
double measured_block_deviation(const Cov& P, const Cov& Q, const MeasurementModel& m);

}  // namespace tradeoff
