// The measurement model of a sensor (which components, which std, which period) and the fusion of
// sensors of one rate, against hand-computed values and against the Kalman filter itself: one
// update with the fused model is two updates with the sensors it fuses.
#include "abstraction/measurement_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "abstraction/kalman_filter.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

Sensor sensor(std::vector<int> measures, std::vector<double> sigmas, double sigma = 0.0) {
  Sensor s;
  s.sigma = sigmas.empty() ? sigma : sigmas.front();
  s.rate_hz = 10.0;
  s.measures = std::move(measures);
  s.component_sigma = std::move(sigmas);
  return s;
}

TEST(MeasurementModel, SensorWithoutMeasuresMeasuresEverything) {
  const MeasurementModel m = measurement_model(sensor({}, {}, 0.2), RobotModel::unicycle, 3);
  EXPECT_EQ(m.dim, 4);
  EXPECT_EQ(m.period_steps, 3);
  EXPECT_EQ(m.measured_count(), 4);
  EXPECT_TRUE(m.is_full_uniform());
  for (int k = 0; k < 4; ++k) EXPECT_EQ(m.sigma[static_cast<std::size_t>(k)], 0.2);
  const MeasurementModel planar = measurement_model(sensor({}, {}, 0.2), RobotModel::linear2d, 1);
  EXPECT_EQ(planar.dim, 2);
  EXPECT_TRUE(planar.is_full_uniform());
  EXPECT_FALSE(planar.measures(2));
}

TEST(MeasurementModel, MeasuresPlaceEachSigmaOnItsComponent) {
  const MeasurementModel m = measurement_model(sensor({3, 2}, {0.05, 0.01}), RobotModel::rover, 2);
  EXPECT_FALSE(m.measures(0));
  EXPECT_FALSE(m.measures(1));
  EXPECT_TRUE(m.measures(2));
  EXPECT_TRUE(m.measures(3));
  EXPECT_EQ(m.sigma[2], 0.01);
  EXPECT_EQ(m.sigma[3], 0.05);
  EXPECT_EQ(m.sigma[0], 0.0);
  EXPECT_FALSE(m.is_full_uniform());
  // Every component with different sigmas is full but not uniform; with equal ones it is both.
  EXPECT_FALSE(measurement_model(sensor({0, 1, 2, 3}, {0.1, 0.1, 0.1, 0.2}), RobotModel::unicycle, 1).is_full_uniform());
  EXPECT_TRUE(measurement_model(sensor({1, 0, 3, 2}, {0.1, 0.1, 0.1, 0.1}), RobotModel::unicycle, 1).is_full_uniform());
}

TEST(MeasurementModel, ComponentNamesFollowTheModel) {
  EXPECT_EQ(component_list_text(RobotModel::unicycle), "x1, x2, v, theta");
  EXPECT_EQ(component_list_text(RobotModel::rover), "x1, x2, v, theta");
  EXPECT_EQ(component_list_text(RobotModel::linear2d), "x1, x2");
}

// sigma 0.3 and 0.4 fuse to 0.3 * 0.4 / 0.5 = 0.24; a component only one sensor measures keeps
// that sensor's sigma; one neither measures stays unmeasured.
TEST(MeasurementModel, FusionAddsTheInformationOfEachComponent) {
  const MeasurementModel gnss = measurement_model(sensor({0, 1}, {0.3, 0.5}), RobotModel::unicycle, 4);
  const MeasurementModel uwb = measurement_model(sensor({0}, {0.4}), RobotModel::unicycle, 4);
  const MeasurementModel f = fuse_measurement_models({gnss, uwb}, {"a", "b"}, "s.yaml");
  EXPECT_EQ(f.period_steps, 4);
  EXPECT_TRUE(f.measures(0));
  EXPECT_TRUE(f.measures(1));
  EXPECT_FALSE(f.measures(2));
  EXPECT_FALSE(f.measures(3));
  EXPECT_NEAR(f.sigma[0], 0.24, 1e-15);
  EXPECT_EQ(f.sigma[1], 0.5);
  EXPECT_EQ(f.sigma[2], 0.0);
  // Fusing with itself halves the variance.
  const MeasurementModel twice = fuse_measurement_models({uwb, uwb}, {"a", "b"}, "s.yaml");
  EXPECT_NEAR(twice.sigma[0], 0.4 / std::sqrt(2.0), 1e-15);
}

// Exact for the Kalman update: the fused measurement gives the posterior that the two
// independent measurements give one after the other (information form: P^-1 + sum H^T R^-1 H).
TEST(MeasurementModel, FusedUpdateEqualsTheTwoSensorsUpdatesInSequence) {
  Eigen::Matrix4d a;
  a << 0.3, 0.1, -0.2, 0.05, 0.0, 0.4, 0.1, 0.2, 0.1, -0.1, 0.2, 0.0, 0.05, 0.3, 0.1, 0.25;
  const Cov prior = a * a.transpose() + 0.01 * Eigen::Matrix4d::Identity();
  const MeasurementModel gnss = measurement_model(sensor({0, 1}, {0.3, 0.5}), RobotModel::unicycle, 1);
  const MeasurementModel wheel = measurement_model(sensor({2, 0}, {0.1, 0.4}), RobotModel::unicycle, 1);
  Cov sequential = prior;
  covariance_update(sequential, gnss);
  covariance_update(sequential, wheel);
  Cov fused = prior;
  covariance_update(fused, fuse_measurement_models({gnss, wheel}, {"a", "b"}, "s.yaml"));
  EXPECT_LT((fused - sequential).cwiseAbs().maxCoeff(), 1e-14);
  // And not the update of either sensor alone.
  Cov one = prior;
  covariance_update(one, gnss);
  EXPECT_GT((one - fused).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(MeasurementModel, FusionRefusesDifferentRates) {
  const MeasurementModel fast = measurement_model(sensor({0, 1}, {0.3, 0.3}), RobotModel::unicycle, 2);
  const MeasurementModel slow = measurement_model(sensor({0, 1}, {0.1, 0.1}), RobotModel::unicycle, 5);
  try {
    fuse_measurement_models({fast, slow}, {"modules[0].sensors[0]", "modules[0].sensors[1]"}, "s.yaml");
    FAIL() << "fused sensors of different periods";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.field(), "modules[0].sensors[1]");
    EXPECT_NE(msg.find("s.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("every 5 integration steps, but modules[0].sensors[0] every 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected the same rate_hz"), std::string::npos) << msg;
  }
}

TEST(MeasurementModel, BlockDeviationComparesOnlyMeasuredRowsAndColumns) {
  Cov P = Cov::Zero(4, 4), Q = Cov::Zero(4, 4);
  P(3, 3) = 5.0;             // theta: unmeasured by a position sensor
  P(0, 3) = P(3, 0) = 2.0;   // position-heading: a row not measured
  P(0, 1) = P(1, 0) = 0.25;  // inside the position block
  const MeasurementModel position = measurement_model(sensor({0, 1}, {0.1, 0.1}), RobotModel::unicycle, 1);
  EXPECT_EQ(measured_block_deviation(P, Q, position), 0.25);
  EXPECT_EQ(measured_block_deviation(P, Q, full_measurement(4, 0.1, 1)), 5.0);
}

}  // namespace
}  // namespace tradeoff
