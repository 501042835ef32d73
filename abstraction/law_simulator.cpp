#include "abstraction/law_simulator.h"

#include <algorithm>
#include <cmath>

#include "abstraction/kalman_filter.h"

namespace tradeoff {

LawSimulator::LawSimulator(const RobotDynamics& dynamics, const CollisionMap& collision,
                           SensorTiming sensors, double eps_mean_m, double eps_var,
                           int timeout_steps)
    : dyn_(dynamics),
      coll_(collision),
      sensors_(sensors),
      eps_mean_m_(eps_mean_m),
      eps_var_(eps_var),
      timeout_steps_(timeout_steps) {}

std::uint64_t LawSimulator::run(BeliefParticles& b, const LawPhase& phase,
                                const RandomStream& process_noise,
                                const RandomStream& measurement_noise,
                                std::uint64_t& step_counter, std::vector<std::uint32_t>& active,
                                ParticleLedger& ledger, std::uint64_t* timeouts,
                                bool linearize_at_estimate) const {
  const int n = dyn_.dim();
  const bool triggered = phase.on_after_steps >= 0;
  const double noise = dyn_.process_noise_scale();
  const Cov Qd = dyn_.process_covariance();
  const double eps2 = eps_mean_m_ * eps_mean_m_;
  std::uint64_t particle_steps = 0;
  double u[kMaxStateDim], xi[kMaxStateDim], xs[kMaxStateDim], xe[kMaxStateDim];

  for (int t = 0;; ++t) {
    if (!triggered && t >= phase.fixed_steps) break;
    if (active.empty()) break;
    if (triggered && t >= timeout_steps_) {
      if (timeouts) *timeouts += active.size();
      active.clear();
      break;
    }
    const bool loc_on = triggered && t >= phase.on_after_steps;
    // The localization's first measurement comes one full period after it switches on.
    if (triggered && t == phase.on_after_steps && t > 0) b.steps_since_measurement = 0;

    // Shared covariance, linearized along the nominal (or this robot's own estimate).
    const double* lin = b.nominal.data();
    if (linearize_at_estimate) {
      for (int d = 0; d < n; ++d) xe[d] = b.xh[d][0];
      lin = xe;
    }
    const Cov F = dyn_.transition_jacobian(lin);
    covariance_predict(b.P, F, Qd);
    dyn_.control(b.nominal.data(), phase.wx, phase.wy, u);
    dyn_.predict(b.nominal.data(), u);

    // One step of the true closed loop for every running particle.
    for (std::uint32_t p : active) {
      for (int d = 0; d < n; ++d) {
        xs[d] = b.x[d][p];
        xe[d] = b.xh[d][p];
      }
      dyn_.control(xe, phase.wx, phase.wy, u);
      process_noise.normal4(p, step_counter, xi);
      dyn_.step(xs, u, xi, noise);
      dyn_.predict(xe, u);
      for (int d = 0; d < n; ++d) {
        b.x[d][p] = xs[d];
        b.xh[d][p] = xe[d];
      }
      ledger.steps_total[p] += 1;
      if (loc_on)
        ledger.steps_on[p] += 1;
      else if (phase.booting)
        ledger.steps_boot[p] += 1;
      if (coll_.collides(xs[0], xs[1])) ledger.collided[p] = 1;
    }
    particle_steps += active.size();
    if (phase.observer) phase.observer->on_step(b, loc_on, phase.booting);

    // Measurement z = x + v at the active sensor's rate; the gain is shared (H = I).
    const int period = loc_on ? sensors_.localization_steps : sensors_.odometry_steps;
    const double sigma = loc_on ? sensors_.sigma_localization : sensors_.sigma_odometry;
    bool measured = false;
    if (++b.steps_since_measurement >= period) {
      b.steps_since_measurement = 0;
      measured = true;
      const Cov K = covariance_update(b.P, sigma);
      double innov[kMaxStateDim];
      for (std::uint32_t p : active) {
        if (ledger.collided[p]) continue;
        measurement_noise.normal4(p, step_counter, xi);
        for (int d = 0; d < n; ++d) innov[d] = b.x[d][p] + sigma * xi[d] - b.xh[d][p];
        for (int r = 0; r < n; ++r) {
          double corr = 0.0;
          for (int c = 0; c < n; ++c) corr += K(r, c) * innov[c];
          b.xh[r][p] += corr;
        }
      }
    }

    // Trigger of eq. (termrule) once localization is on, checked when the estimate is new.
    const bool check_trigger = loc_on && measured && phase.q_target != nullptr &&
                               (b.P - *phase.q_target).cwiseAbs().maxCoeff() < eps_var_;
    std::size_t keep = 0;
    for (std::uint32_t p : active) {
      if (ledger.collided[p]) continue;
      if (check_trigger) {
        const double ex = b.xh[0][p] - phase.wx, ey = b.xh[1][p] - phase.wy;
        if (ex * ex + ey * ey < eps2) continue;  // law finished for this particle
      }
      active[keep++] = p;
    }
    active.resize(keep);
    ++step_counter;
  }
  return particle_steps;
}

}  // namespace tradeoff
