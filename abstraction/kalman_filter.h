// The Kalman filter's covariance side for one matrix: a belief's shared covariance (linear2d,
// or `abstraction.covariance: shared`), the closed-loop robot's own filter and the nominal chain's
// Q_i. Measurements are z = x + v, v ~ N(0, sigma^2 I), so H = I. The per-particle version of the
// same filter is abstraction/covariance_lanes.h.
#pragma once

#include "abstraction/robot_dynamics.h"

namespace tradeoff {

// P <- F P F^T + Qd (one integration step).
void covariance_predict(Cov& P, const Cov& F, const Cov& Qd);

// Measurement update with H = I, R = sigma^2 I: returns the gain K = P (P + R)^-1 and sets
// P <- (I - K) P (symmetrized, so it stays symmetric positive semi-definite in floating point).
Cov covariance_update(Cov& P, double sigma);

// Steady-state a-posteriori covariance of the filter that measures every `steps` integration
// steps with noise sigma: the fixed point of the periodic Riccati recursion
//   P- = Phi P+ Phi^T + Qk,  P+ = P- - P- (P- + R)^-1 P-,  Phi = F^steps,
// with Qk the process noise accumulated over the period. Iterated to convergence.
Cov steady_state_covariance(const Cov& F, const Cov& Qd, double sigma, int steps);

// max-abs residual of that fixed-point equation at P (for tests and sanity checks).
double riccati_residual(const Cov& P, const Cov& F, const Cov& Qd, double sigma, int steps);

}  // namespace tradeoff
