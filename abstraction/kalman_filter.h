// The Kalman filter's covariance side, shared by every particle of a belief (DESIGN.md: for
// linear2d P does not depend on the measurements; for the unicycle/rover it is propagated along
// the noise-free nominal). Measurements are z = x + v, v ~ N(0, sigma^2 I), so H = I.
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
