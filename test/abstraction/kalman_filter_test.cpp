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

// H = [1 0], R = r: the textbook update written out, K = P H^T / (H P H^T + r),
// P+ = (I - K H) P; the gain's column of the unmeasured x2 is zero.
TEST(KalmanFilter, PartialUpdateIsTheTextbookOneWithItsH) {
  Cov P(2, 2);
  P << 0.5, 0.2, 0.2, 0.3;
  MeasurementModel m;
  m.dim = 2;
  m.measured = {true, false, false, false};
  m.sigma = {0.4, 0.0, 0.0, 0.0};
  const Cov prior = P;
  const Cov K = covariance_update(P, m);
  const double s = 0.5 + 0.16;
  EXPECT_NEAR(K(0, 0), 0.5 / s, 1e-15);
  EXPECT_NEAR(K(1, 0), 0.2 / s, 1e-15);
  EXPECT_EQ(K(0, 1), 0.0);
  EXPECT_EQ(K(1, 1), 0.0);
  EXPECT_NEAR(P(0, 0), 0.5 - 0.5 * 0.5 / s, 1e-15);
  EXPECT_NEAR(P(0, 1), 0.2 - 0.5 * 0.2 / s, 1e-15);
  EXPECT_NEAR(P(1, 1), 0.3 - 0.2 * 0.2 / s, 1e-15);
  EXPECT_EQ(P(0, 1), P(1, 0));
  // Eigen's general form with the 1 x 2 H.
  Eigen::Matrix<double, 1, 2> H;
  H << 1.0, 0.0;
  const Eigen::Matrix2d pr = prior;
  const Eigen::Vector2d k = pr * H.transpose() / (H * pr * H.transpose() + Eigen::Matrix<double, 1, 1>(0.16))(0, 0);
  const Eigen::Matrix2d post = (Eigen::Matrix2d::Identity() - k * H) * pr;
  EXPECT_LT((P - Cov(post)).cwiseAbs().maxCoeff(), 1e-15);
}

// One sigma per component with every component measured: R = diag(sigma_k^2), against the
// closed form P+ = (P^-1 + R^-1)^-1.
TEST(KalmanFilter, PerComponentSigmasAreADiagonalR) {
  Cov P(4, 4);
  P << 0.5, 0.1, 0.0, 0.02, 0.1, 0.4, 0.03, 0.0, 0.0, 0.03, 0.2, 0.01, 0.02, 0.0, 0.01, 0.1;
  MeasurementModel m = full_measurement(4, 0.1, 1);
  m.sigma = {0.1, 0.2, 0.05, 0.3};
  const Eigen::Matrix4d R = Eigen::Vector4d(0.01, 0.04, 0.0025, 0.09).asDiagonal();
  const Eigen::Matrix4d expected = (Eigen::Matrix4d(P).inverse() + R.inverse()).inverse();
  covariance_update(P, m);
  EXPECT_LT((P - Cov(expected)).cwiseAbs().maxCoeff(), 1e-14);
}

// A position-only sensor on the unicycle moving at 0.3 m/s: the periodic Riccati recursion with
// its H converges (speed and heading are observable through the motion) to a fixed point, and
// the heading's variance there is larger than with a full sensor of the same sigma.
TEST(KalmanFilter, SteadyStateWithAPartialHSolvesItsRiccatiEquation) {
  Scenario sc;
  sc.model = RobotModel::unicycle;
  sc.dt_s = 0.03125;
  sc.sigma_w = 0.01;
  RobotDynamics dyn(sc);
  const double x[4] = {1.0, 2.0, 0.3, 0.7};
  const Cov F = dyn.transition_jacobian(x);
  MeasurementModel position = full_measurement(4, 0.03, 2);
  position.measured = {true, true, false, false};
  position.sigma = {0.03, 0.03, 0.0, 0.0};
  const Cov P = steady_state_covariance(F, dyn.process_covariance(), position);
  EXPECT_LT(riccati_residual(P, F, dyn.process_covariance(), position), 1e-14);
  const Cov full = steady_state_covariance(F, dyn.process_covariance(), 0.03, 2);
  EXPECT_GT(P(3, 3), 2.0 * full(3, 3));
  EXPECT_GT(P(2, 2), full(2, 2));
}

// At rest (v = 0) a position fix tells nothing about the heading: its variance grows by
// sigma_w^2 dt per step forever, so the recursion has no fixed point there (what the nominal
// chain refuses), while the position block still converges.
TEST(KalmanFilter, PositionOnlySensorAtRestLeavesTheHeadingUnobservable) {
  Scenario sc;
  sc.model = RobotModel::unicycle;
  sc.dt_s = 0.03125;
  sc.sigma_w = 0.01;
  RobotDynamics dyn(sc);
  const double x[4] = {1.0, 2.0, 0.0, 0.7};
  const Cov F = dyn.transition_jacobian(x);
  MeasurementModel position = full_measurement(4, 0.03, 2);
  position.measured = {true, true, false, false};
  position.sigma = {0.03, 0.03, 0.0, 0.0};
  const Cov P = steady_state_covariance(F, dyn.process_covariance(), position);
  const Cov change = riccati_change(P, F, dyn.process_covariance(), position);
  const double q = sc.sigma_w * sc.sigma_w * sc.dt_s;
  EXPECT_NEAR(change(3, 3), 2 * q, 1e-12);  // one period of two steps of pure random walk
  EXPECT_LT(std::abs(change(0, 0)), 1e-15);
  EXPECT_LT(std::abs(change(1, 1)), 1e-15);
}

TEST(KalmanFilter, ExactMeasurementWithoutPriorIsTakenAsIs) {
  Cov P = Cov::Zero(2, 2);
  const Cov K = covariance_update(P, 0.0);
  EXPECT_EQ(K, Cov::Identity(2, 2));
  EXPECT_EQ(P, Cov::Zero(2, 2));
}

}  // namespace
}  // namespace tradeoff
