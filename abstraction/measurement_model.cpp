#include "abstraction/measurement_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/input_error.h"

namespace tradeoff {

int MeasurementModel::measured_count() const {
  int count = 0;
  for (int k = 0; k < dim; ++k) count += measures(k) ? 1 : 0;
  return count;
}

bool MeasurementModel::is_full_uniform() const {
  for (int k = 0; k < dim; ++k)
    if (!measures(k) || sigma[static_cast<std::size_t>(k)] != sigma[0]) return false;
  return dim > 0;
}

MeasurementModel full_measurement(int dim, double sigma, int period_steps) {
  MeasurementModel m;
  m.dim = dim;
  for (int k = 0; k < dim; ++k) {
    m.measured[static_cast<std::size_t>(k)] = true;
    m.sigma[static_cast<std::size_t>(k)] = sigma;
  }
  m.period_steps = period_steps;
  return m;
}

MeasurementModel measurement_model(const Sensor& s, RobotModel model, int period_steps) {
  const int dim = model == RobotModel::linear2d ? 2 : 4;
  if (s.measures.empty()) {
    if (!s.component_sigma.empty())
      throw std::invalid_argument("measurement_model: a sigma list needs the measures it belongs to");
    return full_measurement(dim, s.sigma, period_steps);
  }
  if (!s.component_sigma.empty() && s.component_sigma.size() != s.measures.size())
    throw std::invalid_argument("measurement_model: one sigma per measured component expected");
  MeasurementModel m;
  m.dim = dim;
  m.period_steps = period_steps;
  for (std::size_t e = 0; e < s.measures.size(); ++e) {
    const int k = s.measures[e];
    if (k < 0 || k >= dim) throw std::invalid_argument("measurement_model: component out of range");
    m.measured[static_cast<std::size_t>(k)] = true;
    m.sigma[static_cast<std::size_t>(k)] = s.component_sigma.empty() ? s.sigma : s.component_sigma[e];
  }
  return m;
}

const std::vector<std::string>& state_component_names(RobotModel model) {
  static const std::vector<std::string> planar = {"x1", "x2"};
  static const std::vector<std::string> unicycle = {"x1", "x2", "v", "theta"};
  return model == RobotModel::linear2d ? planar : unicycle;
}

std::string component_list_text(RobotModel model) {
  std::string out;
  for (const std::string& name : state_component_names(model)) out += (out.empty() ? "" : ", ") + name;
  return out;
}

MeasurementModel fuse_measurement_models(const std::vector<MeasurementModel>& models,
                                         const std::vector<std::string>& fields, const std::string& source) {
  if (models.empty() || fields.size() != models.size())
    throw std::invalid_argument("fuse_measurement_models: one field per model, at least one model");
  MeasurementModel fused = models.front();
  std::array<double, kMaxStateDim> information{};  // sum of sigma^-2 per component
  std::array<bool, kMaxStateDim> exact{};
  for (std::size_t s = 0; s < models.size(); ++s) {
    const MeasurementModel& m = models[s];
    if (m.dim != fused.dim) throw std::invalid_argument("fuse_measurement_models: state dimensions differ");
    if (m.period_steps != fused.period_steps)
      throw InputError(source, 0, fields[s],
                       "measures every " + std::to_string(m.period_steps) + " integration steps, but " + fields[0] +
                           " every " + std::to_string(fused.period_steps) +
                           "; only sensors of the same period fuse into one measurement (expected the same rate_hz)");
    for (int k = 0; k < m.dim; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (!m.measured[i]) continue;
      if (m.sigma[i] == 0.0)
        exact[i] = true;
      else
        information[i] += 1.0 / (m.sigma[i] * m.sigma[i]);
    }
  }
  for (int k = 0; k < fused.dim; ++k) {
    const auto i = static_cast<std::size_t>(k);
    fused.measured[i] = exact[i] || information[i] > 0.0;
    fused.sigma[i] = exact[i] || !fused.measured[i] ? 0.0 : 1.0 / std::sqrt(information[i]);
  }
  return fused;
}

double measured_block_deviation(const Cov& P, const Cov& Q, const MeasurementModel& m) {
  double dev = 0.0;
  for (int r = 0; r < m.dim; ++r) {
    if (!m.measures(r)) continue;
    for (int c = 0; c < m.dim; ++c)
      if (m.measures(c)) dev = std::max(dev, std::abs(P(r, c) - Q(r, c)));
  }
  return dev;
}

}  // namespace tradeoff
