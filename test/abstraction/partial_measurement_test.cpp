// Sensors that measure part of the state (docs/scenario-format.md, `measures`), through the
// particle kernel: the linear robot's covariance, shared (the abstraction) and per robot (the
// closed-loop validation's robots run this same kernel with their own covariance), against the
// Kalman recursion with H = [1 0] written out here; the per-particle float update of a unicycle
// measuring its position against a double-precision Eigen reference; and dead reckoning: odometry
// that measures no position lets the position variance grow without bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "abstraction/covariance_lanes.h"
#include "abstraction/law_simulator.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;

BeliefParticles start(const SimulationSetup& setup, std::size_t n, bool per_particle) {
  BeliefParticles b;
  const int dim = setup.dynamics.dim();
  b.resize(dim, n);
  for (int d = 0; d < dim; ++d) {
    std::fill(b.x[d].begin(), b.x[d].end(), setup.chain.initial[static_cast<std::size_t>(d)]);
    std::fill(b.xh[d].begin(), b.xh[d].end(), setup.chain.initial[static_cast<std::size_t>(d)]);
  }
  b.P = Cov::Zero(dim, dim);
  if (per_particle) b.set_per_particle_covariance(b.P);
  b.nominal = setup.chain.initial;
  return b;
}

// One off-law (odometry only, time-triggered) of `steps` steps on every particle of b.
void run_off_law(const SimulationSetup& setup, BeliefParticles& b, int steps) {
  LawPhase ph = setup.law_phase(1);
  ph.fixed_steps = steps;
  ParticleLedger ledger;
  ledger.reset(b.size());
  std::vector<std::uint32_t> active(b.size());
  for (std::size_t p = 0; p < b.size(); ++p) active[p] = static_cast<std::uint32_t>(p);
  const RandomStream proc(StreamKey{9, 0, 0, 1}, StreamPurpose::process);
  const RandomStream meas(StreamKey{9, 0, 0, 1}, StreamPurpose::measurement);
  std::uint64_t counter = 0;
  setup.simulator.run(b, ph, proc, meas, counter, active, ledger, nullptr);
}

// The linear robot, odometry measuring x1 only (sigma 0.2, every 2 steps at dt = 1/32 s): the
// closed-form recursion P <- F P F^T + sigma_w^2 dt I each step and, every second step,
// K = P H^T / (H P H^T + r), P <- (I - K H) P with H = [1 0] (F = I + dt A, A of the model).
Eigen::Matrix2d linear_x1_reference(int steps, double dt, double sigma_w, double sigma) {
  Eigen::Matrix2d A;
  A << -0.3, 0.1, 0.1, -0.3;
  const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + dt * A;
  const Eigen::Matrix2d Q = sigma_w * sigma_w * dt * Eigen::Matrix2d::Identity();
  const Eigen::RowVector2d H(1.0, 0.0);
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  for (int t = 1; t <= steps; ++t) {
    P = F * P * F.transpose() + Q;
    if (t % 2 == 0) {
      const Eigen::Vector2d K = P * H.transpose() / (H * P * H.transpose() + sigma * sigma);
      P = (Eigen::Matrix2d::Identity() - K * H) * P;
    }
  }
  return P;
}

Scenario linear_x1_scenario() {
  return load_scenario_text(
      scenario_yaml({{"model", "linear2d"},
                     {"initial_state", "[1.0, 1.0]"},
                     {"sigma_w", "0.05"},
                     {"odometry", "{sigma: 0.2, rate_hz: 16, measures: [x1]}"}}),
      "linear-x1.yaml");
}

TEST(PartialMeasurement, LinearSharedCovarianceIsTheKalmanRecursionWithHEqualsX1) {
  const Scenario sc = linear_x1_scenario();
  const SimulationSetup setup(sc);
  ASSERT_FALSE(setup.sensors.odometry.measures(1));
  ASSERT_EQ(setup.sensors.odometry.period_steps, 2);
  for (const int steps : {1, 2, 7, 40, 400}) {
    BeliefParticles b = start(setup, 8, false);
    run_off_law(setup, b, steps);
    const Eigen::Matrix2d ref = linear_x1_reference(steps, sc.dt_s, sc.sigma_w, 0.2);
    EXPECT_LT((b.P - Cov(ref)).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + ref.cwiseAbs().maxCoeff())) << steps;
  }
  // Not the full sensor's: x2 is measured only through the coupling, so its variance is larger.
  BeliefParticles b = start(setup, 8, false);
  run_off_law(setup, b, 400);
  Scenario full = sc;
  full.odometry.measures.clear();
  const SimulationSetup full_setup(full);
  BeliefParticles bf = start(full_setup, 8, false);
  run_off_law(full_setup, bf, 400);
  EXPECT_GT(b.P(1, 1), 2.0 * bf.P(1, 1));
}

// The validation's robots: each its own covariance, in single precision, in the corner of the
// 4x4 layout.
TEST(PartialMeasurement, LinearPerRobotCovarianceIsTheSameRecursion) {
  const Scenario sc = linear_x1_scenario();
  const SimulationSetup setup(sc);
  for (const int steps : {2, 7, 400}) {
    BeliefParticles b = start(setup, 5, true);
    run_off_law(setup, b, steps);
    const Eigen::Matrix2d ref = linear_x1_reference(steps, sc.dt_s, sc.sigma_w, 0.2);
    for (std::size_t r = 0; r < b.size(); ++r) {
      const Cov P = b.particle_covariance(r);
      EXPECT_LT((P.topLeftCorner(2, 2) - Cov(ref)).cwiseAbs().maxCoeff(), 1e-5 * ref.cwiseAbs().maxCoeff())
          << steps << " robot " << r;
      EXPECT_EQ(P.bottomRows(2).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

// One update of the float lanes for a unicycle measuring [x1, x2] (and one measuring [v, theta]
// with a sigma each) against the double-precision textbook update with the 2 x 4 H, on random
// positive definite covariances: x_hat += K (H x + sigma eta - H x_hat), P <- (I - K H) P.
TEST(PartialMeasurement, PerParticleUpdateIsTheTextbookOneForAPartialH) {
  struct Case {
    std::array<bool, 4> measured;
    std::array<double, 4> sigma;
  };
  for (const Case& c : {Case{{true, true, false, false}, {0.03, 0.03, 0.0, 0.0}},
                        Case{{false, false, true, true}, {0.0, 0.0, 0.05, 0.02}},
                        Case{{true, false, false, true}, {0.1, 0.0, 0.0, 0.01}}}) {
    MeasurementModel m;
    m.dim = 4;
    m.measured = c.measured;
    m.sigma = c.sigma;
    std::vector<int> rows;
    for (int k = 0; k < 4; ++k)
      if (c.measured[static_cast<std::size_t>(k)]) rows.push_back(k);
    const int k = static_cast<int>(rows.size());
    constexpr std::size_t n = 19;
    std::mt19937_64 gen(11);
    std::normal_distribution<double> normal;
    std::array<std::vector<float>, kCovEntries> p;
    for (auto& e : p) e.resize(n);
    std::array<std::vector<double>, 4> x, xh;
    std::array<std::vector<float>, 4> z;
    for (int d = 0; d < 4; ++d) {
      x[d].resize(n);
      xh[d].resize(n);
      z[d].resize(n);
    }
    std::vector<Eigen::Matrix4d> prior(n);
    for (std::size_t l = 0; l < n; ++l) {
      Eigen::Matrix4d a;
      for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) a(r, s) = 0.05 * normal(gen);
      Eigen::Matrix4d P = a * a.transpose() + 1e-4 * Eigen::Matrix4d::Identity();
      for (int r = 0; r < 4; ++r)
        for (int s = r; s < 4; ++s) p[cov_entry(r, s)][l] = static_cast<float>(P(r, s));
      for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) P(r, s) = p[cov_entry(r, s)][l];  // the float-rounded prior
      prior[l] = P;
      for (int d = 0; d < 4; ++d) {
        xh[d][l] = normal(gen);
        x[d][l] = xh[d][l] + 0.1 * normal(gen);
        z[d][l] = static_cast<float>(normal(gen));
      }
    }
    std::vector<double> run(n, 1.0);
    run[4] = 0.0;  // a frozen lane keeps everything
    const auto xh_before = xh;
    float* pp[kCovEntries];
    for (int e = 0; e < kCovEntries; ++e) pp[e] = p[static_cast<std::size_t>(e)].data();
    double* e4[4] = {xh[0].data(), xh[1].data(), xh[2].data(), xh[3].data()};
    const double* x4[4] = {x[0].data(), x[1].data(), x[2].data(), x[3].data()};
    const float* z4[4] = {z[0].data(), z[1].data(), z[2].data(), z[3].data()};
    update_covariance_lanes(n, e4, x4, z4, pp, run.data(), m);
    for (std::size_t l = 0; l < n; ++l) {
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(k, 4);
      Eigen::MatrixXd R = Eigen::MatrixXd::Zero(k, k);
      Eigen::VectorXd innov(k);
      for (int a = 0; a < k; ++a) {
        const int comp = rows[static_cast<std::size_t>(a)];
        H(a, comp) = 1.0;
        R(a, a) = c.sigma[static_cast<std::size_t>(comp)] * c.sigma[static_cast<std::size_t>(comp)];
        innov[a] = x[comp][l] + c.sigma[static_cast<std::size_t>(comp)] * z[comp][l] - xh_before[comp][l];
      }
      const Eigen::Matrix4d P0 = prior[l];
      const Eigen::MatrixXd K = P0 * H.transpose() * (H * P0 * H.transpose() + R).inverse();
      const Eigen::Matrix4d post = l == 4 ? P0 : Eigen::Matrix4d((Eigen::Matrix4d::Identity() - K * H) * P0);
      const Eigen::Vector4d correction = l == 4 ? Eigen::Vector4d::Zero() : Eigen::Vector4d(K * innov);
      Eigen::Matrix4d got;
      for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) got(r, s) = p[cov_entry(r, s)][l];
      const double scale = P0.cwiseAbs().maxCoeff();
      EXPECT_LT((got - post).cwiseAbs().maxCoeff(), 2e-6 * scale) << "lane " << l;
      for (int d = 0; d < 4; ++d)
        EXPECT_NEAR(xh[d][l] - xh_before[d][l], correction[d], 2e-6) << "lane " << l << " d " << d;
      // An unmeasured component's variance is still reduced through its correlations, never raised.
      for (int d = 0; d < 4; ++d) EXPECT_LE(got(d, d), P0(d, d) + 1e-7 * scale);
    }
  }
}

// Odometry measuring speed and heading only ([v, theta]): nothing measures the position, so the
// filter's position variance grows without bound along an off-law (dead reckoning: at least by
// sigma_w^2 dt per step, so linearly), while the full odometry keeps it below its sigma^2.
TEST(PartialMeasurement, OdometryWithoutPositionDeadReckons) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"odometry", "{sigma: [0.05, 0.02], rate_hz: 16, measures: [v, theta]}"}}), "dr.yaml");
  const SimulationSetup setup(sc);
  const Scenario full_sc = load_scenario_text(scenario_yaml(), "full.yaml");
  const SimulationSetup full(full_sc);
  const double q = sc.sigma_w * sc.sigma_w * sc.dt_s;
  for (const bool per_particle : {true, false}) {
    SCOPED_TRACE(per_particle ? "per particle" : "shared");
    std::vector<double> var, var_full;
    for (const int steps : {400, 800, 1600, 3200}) {
      BeliefParticles b = start(setup, 16, per_particle);
      run_off_law(setup, b, steps);
      var.push_back(per_particle ? b.particle_covariance(3)(0, 0) : b.P(0, 0));
      BeliefParticles bf = start(full, 16, per_particle);
      run_off_law(full, bf, steps);
      var_full.push_back(per_particle ? bf.particle_covariance(3)(0, 0) : bf.P(0, 0));
      EXPECT_GT(var.back(), q * steps) << steps;
    }
    for (std::size_t k = 1; k < var.size(); ++k) {
      EXPECT_GT(var[k] - var[k - 1], 0.9 * q * 400 * static_cast<double>(1 << (k - 1))) << k;  // still growing
    }
    // A measured component's posterior variance is at most its sigma^2 (0.2^2), one step of
    // prediction aside.
    for (const double v : var_full) EXPECT_LT(v, 0.2 * 0.2 + 10 * q);
    EXPECT_GT(var.back(), 10.0 * var_full.back());
  }
}

}  // namespace
}  // namespace tradeoff
