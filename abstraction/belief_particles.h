// BeliefParticles: a belief as N joint samples (true state x, estimate x_hat), stored as
// structure-of-arrays so the per-step loops stream through memory, plus what all particles share:
// the filter covariance P, the noise-free nominal state it is linearized along, and the sensor
// clock (steps since the last measurement).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "abstraction/robot_dynamics.h"

namespace tradeoff {

struct BeliefParticles {
  int dim = 0;
  std::array<std::vector<double>, kMaxStateDim> x;   // true state, component-major
  std::array<std::vector<double>, kMaxStateDim> xh;  // estimate
  Cov P;                                              // shared covariance
  std::array<double, kMaxStateDim> nominal{};         // noise-free nominal (x = x_hat)
  int steps_since_measurement = 0;

  std::size_t size() const { return x[0].size(); }
  void resize(int state_dim, std::size_t n) {
    dim = state_dim;
    for (int d = 0; d < kMaxStateDim; ++d) {
      x[d].assign(d < dim ? n : 0, 0.0);
      xh[d].assign(d < dim ? n : 0, 0.0);
    }
  }
  // Bytes needed for n particles of this dimension (for the memory estimate before allocating).
  static std::size_t bytes_for(int state_dim, std::size_t n) {
    return 2 * static_cast<std::size_t>(state_dim) * n * sizeof(double);
  }
};

}  // namespace tradeoff
