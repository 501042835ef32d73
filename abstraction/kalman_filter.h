// The Kalman filter's covariance side for one matrix: a belief's shared covariance (linear2d,
// or `abstraction.covariance: shared`), the nominal chain's Q_i and tests' references.
// Measurements are z = H x + v, v ~ N(0, R), H the rows of I for the measured components and
// R = diag(sigma_k^2) (abstraction/measurement_model.h). The per-particle version of the same
// filter is abstraction/covariance_lanes.h.
#pragma once

#include "abstraction/measurement_model.h"
#include "abstraction/robot_dynamics.h"

namespace tradeoff {

// P <- F P F^T + Qd (one integration step).
void covariance_predict(Cov& P, const Cov& F, const Cov& Qd);

// Measurement update: returns the gain K = P H^T (H P H^T + R)^-1 H (the gain as an n x n matrix
// whose columns of unmeasured components are zero, so that x_hat += K (z_full - x_hat) for any
// values in those components) and sets P <- P - K H P (symmetrized, so it stays symmetric
// positive semi-definite in floating point).
Cov covariance_update(Cov& P, const MeasurementModel& m);
// The same with H = I, R = sigma^2 I; sigma = 0 is an exact measurement (K = I, P = 0).
Cov covariance_update(Cov& P, double sigma);

// Steady-state a-posteriori covariance of the filter that measures with m every m.period_steps
// integration steps: the fixed point of the periodic Riccati recursion
//   P- = Phi P+ Phi^T + Qk,  P+ = P- - P- H^T (H P- H^T + R)^-1 H P-,  Phi = F^steps,
// with Qk the process noise accumulated over the period. Iterated from P = 0 until the change
// is below 1e-15 (1 + max |P|), or it stops decreasing (rounding noise), or a budget of
// iterations runs out: a component the measurements leave undetectable (a random walk nothing
// measures) never converges, and riccati_residual says so.
Cov steady_state_covariance(const Cov& F, const Cov& Qd, const MeasurementModel& m);
Cov steady_state_covariance(const Cov& F, const Cov& Qd, double sigma, int steps);

// The change one period of that recursion makes to P, per entry (0 at the fixed point).
Cov riccati_change(const Cov& P, const Cov& F, const Cov& Qd, const MeasurementModel& m);
// max-abs residual of the fixed-point equation at P (for tests and sanity checks).
double riccati_residual(const Cov& P, const Cov& F, const Cov& Qd, const MeasurementModel& m);
double riccati_residual(const Cov& P, const Cov& F, const Cov& Qd, double sigma, int steps);

}  // namespace tradeoff
