#include "abstraction/robot_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "abstraction/kalman_filter.h"

namespace tradeoff {
namespace {

Scenario scenario_of(RobotModel m) {
  Scenario sc;
  sc.model = m;
  sc.dt_s = 0.01;
  sc.sigma_w = 0.05;
  return sc;
}

class DynamicsContract : public ::testing::TestWithParam<RobotModel> {};

// Zero noise: the step with noise scale 0 is the deterministic Euler rollout of f.
TEST_P(DynamicsContract, ZeroNoiseEqualsTheDeterministicRollout) {
  const RobotDynamics dyn(scenario_of(GetParam()));
  double a[4] = {1.0, 2.0, 0.2, 0.3}, b[4] = {1.0, 2.0, 0.2, 0.3};
  const double xi[4] = {0.7, -1.2, 0.4, 2.0};
  for (int t = 0; t < 500; ++t) {
    double u[4];
    dyn.control(a, 4.0, 3.0, u);
    dyn.step(a, u, xi, 0.0);
    dyn.predict(b, u);
  }
  for (int d = 0; d < dyn.dim(); ++d) EXPECT_EQ(a[d], b[d]);
}

TEST_P(DynamicsContract, ControllerDrivesTheRobotToTheWaypoint) {
  const RobotDynamics dyn(scenario_of(GetParam()));
  double x[4] = {1.0, 2.0, 0.0, 0.0};
  for (int t = 0; t < 6000; ++t) {
    double u[4];
    dyn.control(x, 3.0, 2.5, u);
    dyn.predict(x, u);
  }
  EXPECT_NEAR(x[0], 3.0, 1e-3);
  EXPECT_NEAR(x[1], 2.5, 1e-3);
}

// The Jacobian against central finite differences of the noise-free step.
TEST_P(DynamicsContract, JacobianMatchesFiniteDifferences) {
  const RobotDynamics dyn(scenario_of(GetParam()));
  const double x0[4] = {1.0, 2.0, 0.3, 0.4};
  const double u[4] = {0.1, -0.2, 0, 0};
  const Cov F = dyn.transition_jacobian(x0);
  const double h = 1e-6;
  for (int c = 0; c < dyn.dim(); ++c) {
    double xp[4], xm[4];
    std::copy(x0, x0 + 4, xp);
    std::copy(x0, x0 + 4, xm);
    xp[c] += h;
    xm[c] -= h;
    dyn.predict(xp, u);
    dyn.predict(xm, u);
    for (int r = 0; r < dyn.dim(); ++r) EXPECT_NEAR(F(r, c), (xp[r] - xm[r]) / (2 * h), 1e-7) << r << "," << c;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, DynamicsContract,
                         ::testing::Values(RobotModel::unicycle, RobotModel::linear2d, RobotModel::rover));

TEST(RoverDynamics, RespectsItsSpeedAndTurnRateLimits) {
  Scenario sc = scenario_of(RobotModel::rover);
  const RobotDynamics dyn(sc);
  double x[4] = {0, 0, 0, 0};
  for (int t = 0; t < 2000; ++t) {
    double u[4] = {0, 0, 0, 0};
    dyn.control(x, 30.0, 10.0, u);
    EXPECT_LE(std::abs(u[0]), sc.rover.max_accel_mps2 + 1e-12);
    EXPECT_LE(std::abs(u[1]), sc.rover.max_turn_rate_radps + 1e-12);
    dyn.predict(x, u);
    EXPECT_LE(std::abs(x[2]), sc.rover.max_speed_mps + 1e-12);
  }
}

TEST(LinearDynamics, LqrGainSolvesTheDiscreteRiccatiEquation) {
  Eigen::Matrix2d A;
  A << -0.3, 0.1, 0.1, -0.3;
  const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + 0.01 * A, G = 0.01 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d K = lqr_gain(F, G, 0.01, 0.01);
  // The closed loop F - G K must be stable.
  const Eigen::Vector2cd ev = (F - G * K).eigenvalues();
  for (int k = 0; k < 2; ++k) EXPECT_LT(std::abs(ev[k]), 1.0);
}

// The linear robot's gain is the discrete-time LQR of the Euler model F = I + dt A, G = dt I with
// weights q dt I and r dt I (docs/semantics.md), not the continuous-time LQR of (A, I, q I, r I).
// A is symmetric with eigenvectors (1, 1)/sqrt2, (1, -1)/sqrt2 (eigenvalues -0.2, -0.4), so
// both gains are V diag(k_j) V^T with scalar closed forms: the discrete k_j = g s f / (r' + g^2 s),
// s the positive root of g^2 s^2 + (r' - q' g^2 - f^2 r') s - q' r' = 0 (f = 1 + dt lambda_j,
// g = dt, q' = q dt, r' = r dt), and the continuous k_j = lambda_j + sqrt(lambda_j^2 + q / r).
TEST(LinearDynamics, GainIsTheDiscreteLqrOfTheEulerModelNotTheContinuousOne) {
  Scenario sc = scenario_of(RobotModel::linear2d);
  sc.dt_s = 0.0125;
  sc.controller.lqr_q = 10.0;
  sc.controller.lqr_r = 1.0;
  const RobotDynamics dyn(sc);
  const double dt = sc.dt_s, q = 10.0, r = 1.0, lambda[2] = {-0.2, -0.4};
  double k_disc[2], k_cont[2];
  for (int j = 0; j < 2; ++j) {
    const double f = 1 + dt * lambda[j], g = dt, qd = q * dt, rd = r * dt;
    const double a = g * g, b = rd - qd * g * g - f * f * rd, c = -qd * rd;
    const double s = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    k_disc[j] = g * s * f / (rd + g * g * s);
    k_cont[j] = lambda[j] + std::sqrt(lambda[j] * lambda[j] + q / r);
  }
  // u = -K (x_hat - w) - A w: with w = 0 and x_hat a unit vector, u is minus a column of K.
  Eigen::Matrix2d K;
  for (int c = 0; c < 2; ++c) {
    const double xh[kMaxStateDim] = {c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, 0.0, 0.0};
    double u[kMaxStateDim] = {};
    dyn.control(xh, 0.0, 0.0, u);
    K(0, c) = -u[0];
    K(1, c) = -u[1];
  }
  const Eigen::Matrix2d expected{{0.5 * (k_disc[0] + k_disc[1]), 0.5 * (k_disc[0] - k_disc[1])},
                                 {0.5 * (k_disc[0] - k_disc[1]), 0.5 * (k_disc[0] + k_disc[1])}};
  const Eigen::Matrix2d continuous{{0.5 * (k_cont[0] + k_cont[1]), 0.5 * (k_cont[0] - k_cont[1])},
                                   {0.5 * (k_cont[0] - k_cont[1]), 0.5 * (k_cont[0] + k_cont[1])}};
  EXPECT_LT((K - expected).cwiseAbs().maxCoeff(), 1e-9) << K;
  // The continuous gain is larger by O(dt): far more than any rounding.
  EXPECT_GT((continuous - K).cwiseAbs().maxCoeff(), 1e-2) << continuous;
}

}  // namespace
}  // namespace tradeoff
