// The Kalman filter for many particles at once, each with its own covariance: the extended filter
// of the unicycle and rover linearized at each estimate, and the linear robot's filter (for the
// validation's robots, whose measurement histories differ). Structure-of-arrays over lanes,
// masked by `run` (1.0 running, 0.0 frozen), so the loops vectorize. The linear robot's 2x2
// covariance sits in the top-left corner of the 4x4 layout with zeros around it.
#pragma once

#include <cstddef>

#include "abstraction/belief_particles.h"
#include "abstraction/measurement_model.h"

// Compiled once per instruction set, into the namespace TRADEOFF_KERNEL_NS names (see
// abstraction/CMakeLists.txt); everything else, the tests included, sees the generic build.
#ifndef TRADEOFF_KERNEL_NS
#define TRADEOFF_KERNEL_NS kernel_generic
#endif

namespace tradeoff {
namespace TRADEOFF_KERNEL_NS {

// Pointers to the lanes' covariance entries, indexed by cov_entry(r, c).
using CovLanes = float* const*;

// P <- F P F^T + q I for every running lane, with F = I + dt df/dx at the lane's estimate
// (speed e2 = x_hat[2], heading x_hat[3] given by its cosine and sine); q = sigma_w^2 dt.
void predict_covariance_lanes(std::size_t n, const double* e2, const double* cos_e3, const double* sin_e3,
                              CovLanes p, const double* run, double dt_s, double q);

// P <- F P F^T + q I on the top-left 2x2 block for every running lane (the linear robot: F is
// the same for every state).
void predict_covariance_lanes_linear(std::size_t n, CovLanes p, const double* run, const double (&f)[2][2],
                                     double q);

// Measurement z = H x + diag(sigma) noise of the components m measures, for every running lane:
// x_hat += K (z - H x_hat), P <- P - K H P with K = P H^T (H P H^T + R)^-1, through the Cholesky
// factor of P + R in which an unmeasured component's pivot is dropped (its inverse pivot is 0,
// so its row and column leave the factor). All four normals of `noise` are drawn whatever m
// measures, so that the random streams do not depend on it. With H = I and one sigma, sigma = 0
// is an exact measurement (x_hat = x, P = 0); a partial H needs positive sigmas.
void update_covariance_lanes(std::size_t n, double* const* xh, const double* const* x,
                             const float* const* noise, CovLanes p, const double* run,
                             const MeasurementModel& m);

// For the trigger of eq. (termrule): stop[l] = 1 where lane l runs, max |P_l - Q| < eps_var over
// the entries whose row and column `loc` measures (all of them when it measures everything) and
// the estimate is within eps_mean of the waypoint (squared distance below eps2). Returns how many.
// A Q smaller than 4x4 is compared as if padded with zeros.
std::size_t trigger_lanes(std::size_t n, const double* xh0, const double* xh1, CovLanes p,
                          const double* run, const Cov& q_target, const MeasurementModel& loc,
                          double eps_var, double wx, double wy, double eps2, unsigned char* stop);

}  // namespace TRADEOFF_KERNEL_NS
using namespace TRADEOFF_KERNEL_NS;
}  // namespace tradeoff
