#include "abstraction/kalman_filter.h"

#include <gtest/gtest.h>

#include <random>

namespace tradeoff {
namespace {

TEST(KalmanFilter, ScalarUpdateMatchesClosedForm) {
  // One predict from P = 0 gives Qd; the update gives Qd sigma^2 / (Qd + sigma^2).
  Cov P = Cov::Zero(2, 2);
  const Cov F = Cov::Identity(2, 2);
  const double qd = 0.04, sigma = 0.3;
  const Cov Qd = Cov::Identity(2, 2) * qd;
  covariance_predict(P, F, Qd);
  EXPECT_DOUBLE_EQ(P(0, 0), qd);
  const Cov K = covariance_update(P, sigma);
  const double expected = qd * sigma * sigma / (qd + sigma * sigma);
  EXPECT_NEAR(P(0, 0), expected, 1e-15);
  EXPECT_NEAR(P(1, 1), expected, 1e-15);
  EXPECT_NEAR(P(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(K(0, 0), qd / (qd + sigma * sigma), 1e-15);
}

TEST(KalmanFilter, SteadyStateOfRandomWalkMatchesScalarRiccati) {
  // x+ = x + w, Var w = q, measured every step with R = r: P- = P + q, P = P- r / (P- + r),
  // whose fixed point is P = (-q + sqrt(q^2 + 4 q r)) / 2.
  const double q = 0.01, r = 0.09;
  const Cov P = steady_state_covariance(Cov::Identity(1, 1), Cov::Identity(1, 1) * q, std::sqrt(r), 1);
  EXPECT_NEAR(P(0, 0), (-q + std::sqrt(q * q + 4 * q * r)) / 2, 1e-14);
}

TEST(KalmanFilter, SteadyStateSolvesThePeriodicRiccatiEquation) {
  Scenario sc;
  sc.model = RobotModel::unicycle;
  sc.dt_s = 0.03125;
  sc.sigma_w = 0.01;
  RobotDynamics dyn(sc);
  const double x[4] = {1.0, 2.0, 0.05, 0.7};
  const Cov F = dyn.transition_jacobian(x);
  for (int steps : {1, 2, 5}) {
    const Cov P = steady_state_covariance(F, dyn.process_covariance(), 0.03, steps);
    EXPECT_LT(riccati_residual(P, F, dyn.process_covariance(), 0.03, steps), 1e-15);
    EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-18);
    EXPECT_GT(P.llt().info() == Eigen::Success ? 1 : 0, 0);
  }
}

TEST(KalmanFilter, CovarianceStaysSymmetricPositiveSemiDefinite) {
  std::mt19937 gen(7);  // only to pick test inputs
  std::uniform_real_distribution<double> angle(-3.0, 3.0), speed(0.0, 0.5);
  Scenario sc;
  sc.model = RobotModel::unicycle;
  sc.dt_s = 0.02;
  sc.sigma_w = 0.05;
  RobotDynamics dyn(sc);
  Cov P = Cov::Zero(4, 4);
  for (int t = 0; t < 5000; ++t) {
    const double x[4] = {0, 0, speed(gen), angle(gen)};
    covariance_predict(P, dyn.transition_jacobian(x), dyn.process_covariance());
    if (t % 3 == 0) covariance_update(P, t % 2 ? 0.2 : 0.01);
    ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::Matrix4d P4 = P;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(P4);
    ASSERT_GE(es.eigenvalues().minCoeff(), -1e-15);
  }
}

TEST(KalmanFilter, ExactMeasurementWithoutPriorIsTakenAsIs) {
  Cov P = Cov::Zero(2, 2);
  const Cov K = covariance_update(P, 0.0);
  EXPECT_EQ(K, Cov::Identity(2, 2));
  EXPECT_EQ(P, Cov::Zero(2, 2));
}

}  // namespace
}  // namespace tradeoff
