// The extended Kalman filter of the unicycle and rover for many particles at once, each with its
// own covariance linearized at its own estimate (the robot's filter, not one along the nominal).
// Structure-of-arrays over lanes, masked by `run` (1.0 running, 0.0 frozen), so the loops vectorize.
#pragma once

#include <cstddef>

#include "abstraction/belief_particles.h"

namespace tradeoff {

// Pointers to the lanes' covariance entries, indexed by cov_entry(r, c).
using CovLanes = double* const*;

// P <- F P F^T + q I for every running lane, with F = I + dt df/dx at the lane's estimate
// (speed e2 = x_hat[2], heading e3 = x_hat[3]); q = sigma_w^2 dt.
void predict_covariance_lanes(std::size_t n, const double* e2, const double* e3, CovLanes p,
                              const double* run, double dt_s, double q);

// Measurement z = x + sigma * noise (H = I) for every running lane: x_hat += K (z - x_hat),
// P <- (I - K) P with K = P (P + sigma^2 I)^-1, through the Cholesky factor of P + sigma^2 I.
// sigma = 0 is an exact measurement (x_hat = x, P = 0).
void update_covariance_lanes(std::size_t n, double* const* xh, const double* const* x,
                             const double* const* noise, CovLanes p, const double* run, double sigma);

// For the trigger of eq. (termrule): stop[l] = 1 where lane l runs, max |P_l - Q| < eps_var and
// the estimate is within eps_mean of the waypoint (squared distance below eps2). Returns how many.
std::size_t trigger_lanes(std::size_t n, const double* xh0, const double* xh1, CovLanes p,
                          const double* run, const Cov& q_target, double eps_var, double wx,
                          double wy, double eps2, unsigned char* stop);

}  // namespace tradeoff
