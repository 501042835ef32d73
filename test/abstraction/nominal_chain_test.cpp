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
#include "common/input_error.h"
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

// The same chain with a localization that measures x1 only (H = [1 0]): Q_i is that filter's own
// steady state (an Eigen iteration of the periodic Riccati recursion with H here), and the trigger
// compares only the measured block, |P(0,0) - Q(0,0)| < eps_var; x2's variance converges too
// (the linear robot is stable), to a larger value than with a full sensor.
TEST(NominalChain, PositionComponentLocalizationTriggersOnItsMeasuredBlock) {
  const std::string yaml = scenario_yaml(
      {{"model", "linear2d"},
       {"dt", "0.0125"},
       {"sigma_w", "0.07"},
       {"odometry", "{sigma: 0.2, rate_hz: 20}"},
       {"localization", "{sigma: 0.03, rate_hz: 10, measures: [x1]}"},
       {"controller", "{lqr: {q: 10.0, r: 1.0}, eps_mean_m: 0.0072, eps_var: 1.0e-4, timeout_s: 60, "
                      "reach_radius_m: 0.0004}"},
       {"initial_state", "[0.6, 1.15]"},
       {"waypoints", "[[0.918, 1.15], [1.236, 1.15], [1.3, 1.45]]"},
       {"target", "[[1.2, 1.35], [1.4, 1.35], [1.4, 1.55], [1.2, 1.55]]"}});
  const Scenario sc = load_scenario_text(yaml, "linear-x1.yaml");
  const SimulationSetup setup(sc);
  const double dt = 0.0125, qw = 0.07 * 0.07 * dt, r = 0.03 * 0.03;
  const int L = 8, timeout = 4800;
  Eigen::Matrix2d A;
  A << -0.3, 0.1, 0.1, -0.3;
  const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + dt * A;
  const Eigen::Matrix2d Qd = qw * Eigen::Matrix2d::Identity();
  auto update = [&](Eigen::Matrix2d& P) {
    const Eigen::Vector2d K = P.col(0) / (P(0, 0) + r);
    P = P - K * P.row(0);
    P = 0.5 * (P + P.transpose()).eval();
  };
  Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
  for (int it = 0; it < 100000; ++it) {
    Eigen::Matrix2d next = Q;
    for (int k = 0; k < L; ++k) next = F * next * F.transpose() + Qd;
    update(next);
    const double change = (next - Q).cwiseAbs().maxCoeff();
    Q = next;
    if (change < 1e-17) break;
  }
  // The closed loop's error in the eigenbasis, as in the test above.
  double m[2];
  for (int j = 0; j < 2; ++j) {
    const double f = 1 + dt * kLambda[j];
    m[j] = f - dt * scalar_dlqr_gain(f, dt, 10.0 * dt, 1.0 * dt);
  }
  std::array<double, 2> start = {0.6, 1.15};
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  for (int i = 1; i <= 3; ++i) {
    SCOPED_TRACE(i);
    const Point2 w = sc.waypoints[static_cast<std::size_t>(i - 1)];
    std::array<double, 2> e = to_eigen(start[0] - w.x_m, start[1] - w.y_m);
    int trigger = -1;
    std::array<double, 2> at_trigger{};
    for (int k = 1; k <= 4 * timeout && trigger < 0; ++k) {
      P = F * P * F.transpose() + Qd;
      for (int j = 0; j < 2; ++j) e[static_cast<std::size_t>(j)] *= m[j];
      const double d2 = e[0] * e[0] + e[1] * e[1];
      if (k % L == 0) {
        update(P);
        if (d2 < 0.0072 * 0.0072 && k <= timeout && std::abs(P(0, 0) - Q(0, 0)) < 1e-4) {
          trigger = k;
          const std::array<double, 2> x = from_eigen(e);
          at_trigger = {w.x_m + x[0], w.y_m + x[1]};
        }
      }
    }
    const NominalLaw& law = setup.chain.law(i);
    EXPECT_EQ(law.trigger_steps, trigger);
    EXPECT_NEAR(law.belief_mean[0], at_trigger[0], 1e-12);
    EXPECT_NEAR(law.belief_mean[1], at_trigger[1], 1e-12);
    EXPECT_LT((law.q - Cov(Q)).cwiseAbs().maxCoeff(), 1e-13);
    start = at_trigger;
    P = Q;
  }
  // x2 is measured only through the coupling: its steady-state variance exceeds the full sensor's.
  Scenario full = sc;
  full.modules[0].sensor.measures.clear();
  const SimulationSetup full_setup(full);
  EXPECT_GT(setup.chain.law(1).q(1, 1), 1.5 * full_setup.chain.law(1).q(1, 1));
}

// A localization that measures no position cannot localize: its position variance grows without
// bound, so there is no Q_i for the on-law to reach. Refused, naming the field, the law and what
// to add.
TEST(NominalChain, RefusesALocalizationWhoseCovarianceCannotConverge) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"localization", "{sigma: 0.03, rate_hz: 16, measures: [v, theta]}"}}), "vt.yaml");
  try {
    const SimulationSetup setup(sc);
    FAIL() << "a localization without position was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.field(), "sensors.localization.measures");
    EXPECT_NE(msg.find("vt.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("law 1 (toward waypoint 1, trajectory.waypoints[0])"), std::string::npos) << msg;
    EXPECT_NE(msg.find("variance of x1, x2 grows without bound"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected x1, x2 added to sensors.localization.measures"), std::string::npos) << msg;
  }
  // A position sensor on the same robot converges (the motion makes v and theta observable).
  EXPECT_NO_THROW(SimulationSetup(load_scenario_text(
      scenario_yaml({{"localization", "{sigma: 0.03, rate_hz: 16, measures: [x1, x2]}"}}), "xy.yaml")));
}

}  // namespace
}  // namespace tradeoff
