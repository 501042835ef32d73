// BeliefParticles: a belief as N joint samples (true state x, estimate x_hat), stored as
// structure-of-arrays so the per-step loops stream through memory, plus what all particles share:
// the noise-free nominal state and the sensor clock (steps since the last measurement). The
// filter covariance is either one matrix shared by all particles (P) or one per particle (p: the
// ten entries of its upper triangle; the extended filter of the unicycle and rover, and every
// robot of the closed-loop validation, whose filters run on their own measurement histories).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "abstraction/robot_dynamics.h"

namespace tradeoff {

// Entries of a symmetric 4x4 covariance stored per particle, row-major upper triangle:
// (0,0) (0,1) (0,2) (0,3) (1,1) (1,2) (1,3) (2,2) (2,3) (3,3).
constexpr int kCovEntries = 10;
constexpr int cov_entry(int r, int c) {
  return r <= c ? r * kMaxStateDim - r * (r - 1) / 2 + (c - r) : cov_entry(c, r);
}

struct BeliefParticles {
  int dim = 0;
  std::array<std::vector<double>, kMaxStateDim> x;   // true state, component-major
  std::array<std::vector<double>, kMaxStateDim> xh;  // estimate
  Cov P;                                              // shared covariance (when p is empty)
  std::array<std::vector<double>, kCovEntries> p;     // per-particle covariance, entry-major
  std::array<double, kMaxStateDim> nominal{};         // noise-free nominal (x = x_hat)
  int steps_since_measurement = 0;
  // The random streams are keyed by slot + stream_offset: a block of validation robots held from
  // slot 0 draws the numbers of their global run indices.
  std::uint32_t stream_offset = 0;

  std::size_t size() const { return x[0].size(); }
  bool per_particle_covariance() const { return !p[0].empty(); }
  void resize(int state_dim, std::size_t n) {
    dim = state_dim;
    for (int d = 0; d < kMaxStateDim; ++d) {
      x[d].assign(d < dim ? n : 0, 0.0);
      xh[d].assign(d < dim ? n : 0, 0.0);
    }
  }
  // Gives every particle its own copy of `cov` (4x4, or smaller and padded with zeros).
  void set_per_particle_covariance(const Cov& cov) {
    for (int r = 0; r < kMaxStateDim; ++r)
      for (int c = r; c < kMaxStateDim; ++c)
        p[cov_entry(r, c)].assign(size(), r < cov.rows() && c < cov.cols() ? cov(r, c) : 0.0);
  }
  Cov particle_covariance(std::size_t k) const {
    Cov c(kMaxStateDim, kMaxStateDim);
    for (int r = 0; r < kMaxStateDim; ++r)
      for (int s = 0; s < kMaxStateDim; ++s) c(r, s) = p[cov_entry(r, s)][k];
    return c;
  }
  // Bytes needed for n particles of this dimension (for the memory estimate before allocating).
  static std::size_t bytes_for(int state_dim, std::size_t n, bool per_particle_covariance) {
    const std::size_t per = 2 * static_cast<std::size_t>(state_dim) + (per_particle_covariance ? kCovEntries : 0);
    return per * n * sizeof(double);
  }
};

}  // namespace tradeoff
