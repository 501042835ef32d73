// The nominal chain (docs/semantics.md, "The nominal chain") of the linear robot against an
// independent closed form. A = [[-0.3, 0.1], [0.1, -0.3]] is symmetric with eigenvectors
// (1, 1)/sqrt2 and (1, -1)/sqrt2 (eigenvalues -0.2, -0.4); F = I + dt A, G = dt I and the
// isotropic weights and noises keep every matrix diagonal in that basis, so the discrete LQR,
// the closed loop's error, the filter's covariance and its steady state are each two scalar
// recursions with closed forms. The rules the expectation encodes: the gain is the discrete one,
// the covariance starts at 0 and each later law from Q_{i-1}, the clock restarts at each law,
// the reach disc and the trigger are strict, the loop runs on past the trigger to the reach disc,
// and the next law starts from the state at the trigger.
#include "abstraction/nominal_chain.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;

constexpr double kLambda[2] = {-0.2, -0.4};  // eigenvalues of A
const double kInvSqrt2 = 1.0 / std::sqrt(2.0);

// Positive root of the scalar discrete Riccati equation s = q + f^2 s - (f s g)^2 / (r + g^2 s):
// g^2 s^2 + (r - q g^2 - f^2 r) s - q r = 0. Returns the gain k = g s f / (r + g^2 s).
double scalar_dlqr_gain(double f, double g, double q, double r) {
  const double a = g * g, b = r - q * g * g - f * f * r, c = -q * r;
  const double s = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return g * s * f / (r + g * g * s);
}

// Steady-state a-posteriori variance of x+ = f x + w (variance qw per step), measured every L
// steps with noise sigma: p = (a p + b) s2 / (a p + b + s2), a = f^(2L), b = qw sum_{k<L} f^(2k).
double scalar_steady_state(double f, double qw, double sigma, int L) {
  const double a = std::pow(f, 2 * L), b = qw * (1 - a) / (1 - f * f), s2 = sigma * sigma;
  const double B = b + s2 * (1 - a);
  return (-B + std::sqrt(B * B + 4 * a * b * s2)) / (2 * a);
}

std::array<double, 2> to_eigen(double x, double y) { return {kInvSqrt2 * (x + y), kInvSqrt2 * (x - y)}; }
std::array<double, 2> from_eigen(const std::array<double, 2>& e) { return to_eigen(e[0], e[1]); }

TEST(NominalChain, LinearChainMatchesTheEigenbasisClosedForm) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"model", "linear2d"},
                     {"dt", "0.0125"},
                     {"sigma_w", "0.07"},
                     {"odometry", "{sigma: 0.2, rate_hz: 20}"},
                     {"localization", "{sigma: 0.03, rate_hz: 10}"},
                     {"controller", "{lqr: {q: 10.0, r: 1.0}, eps_mean_m: 0.0072, eps_var: 1.0e-4, timeout_s: 60, "
                                    "reach_radius_m: 0.0004}"},
                     {"initial_state", "[0.6, 1.15]"},
                     {"waypoints", "[[0.918, 1.15], [1.236, 1.15], [1.3, 1.45]]"},
                     {"target", "[[1.2, 1.35], [1.4, 1.35], [1.4, 1.55], [1.2, 1.55]]"}}),
      "linear.yaml");
  const SimulationSetup setup(sc);
  const double dt = 0.0125, qw = 0.07 * 0.07 * dt, sigma = 0.03;
  const int L = 8;  // 10 Hz at 80 steps/s
  const int timeout = 4800;
  ASSERT_EQ(setup.sensors.localization.period_steps, L);

  double f[2], m[2], q_ss[2];
  for (int j = 0; j < 2; ++j) {
    f[j] = 1 + dt * kLambda[j];
    const double k = scalar_dlqr_gain(f[j], dt, 10.0 * dt, 1.0 * dt);
    m[j] = f[j] - dt * k;  // the closed loop's error: e+ = (F - G K) e
    q_ss[j] = scalar_steady_state(f[j], qw, sigma, L);
  }

  std::array<double, 2> start = {0.6, 1.15};
  double p[2] = {0.0, 0.0};  // s_0^0: P = 0
  for (int i = 1; i <= 3; ++i) {
    SCOPED_TRACE(i);
    const Point2 w = sc.waypoints[static_cast<std::size_t>(i - 1)];
    std::array<double, 2> e = to_eigen(start[0] - w.x_m, start[1] - w.y_m);
    int reach = -1, trigger = -1;
    std::array<double, 2> at_trigger{};
    for (int k = 1; k <= 4 * timeout && (reach < 0 || trigger < 0); ++k) {
      for (int j = 0; j < 2; ++j) {
        p[j] = f[j] * f[j] * p[j] + qw;
        e[static_cast<std::size_t>(j)] *= m[j];
      }
      const double d2 = e[0] * e[0] + e[1] * e[1];  // the basis is orthonormal
      if (reach < 0 && d2 < 0.0004 * 0.0004) reach = k;
      if (k % L == 0) {  // the clock restarts at every law
        for (int j = 0; j < 2; ++j) p[j] = p[j] * sigma * sigma / (p[j] + sigma * sigma);
        // max_entry |P - Q| = (|dp_1| + |dp_2|) / 2 for P - Q = V diag(dp) V^T.
        const double dev = 0.5 * (std::abs(p[0] - q_ss[0]) + std::abs(p[1] - q_ss[1]));
        if (trigger < 0 && d2 < 0.0072 * 0.0072 && k <= timeout && dev < 1e-4) {
          trigger = k;
          const std::array<double, 2> x = from_eigen(e);
          at_trigger = {w.x_m + x[0], w.y_m + x[1]};
        }
      }
    }
    const NominalLaw& law = setup.chain.law(i);
    EXPECT_EQ(law.delta_steps, reach);
    EXPECT_EQ(law.trigger_steps, trigger);
    // This geometry triggers (7.2 mm) before it settles into the 0.4 mm reach disc, so Delta t_i
    // comes from running on past the trigger.
    EXPECT_LT(trigger, reach);
    EXPECT_NEAR(law.belief_mean[0], at_trigger[0], 1e-12);
    EXPECT_NEAR(law.belief_mean[1], at_trigger[1], 1e-12);
    // Q_i = V diag(q_ss) V^T.
    EXPECT_NEAR(law.q(0, 0), 0.5 * (q_ss[0] + q_ss[1]), 1e-15);
    EXPECT_NEAR(law.q(0, 1), 0.5 * (q_ss[0] - q_ss[1]), 1e-15);
    EXPECT_NEAR(law.q(1, 1), 0.5 * (q_ss[0] + q_ss[1]), 1e-15);
    // The next law starts from the state at the trigger with P = Q_i.
    start = at_trigger;
    p[0] = q_ss[0];
    p[1] = q_ss[1];
  }
}

}  // namespace
}  // namespace tradeoff
