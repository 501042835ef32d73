// The per-particle extended filter, which runs in single precision, against the textbook one in
// double (Eigen products and the LLT-based update of kalman_filter.h), lane by lane and over long
// runs, and the particle kernel with per-particle covariances against the same particles
// simulated one at a time.
#include "abstraction/covariance_lanes.h"

#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "abstraction/kalman_filter.h"
#include "abstraction/law_kernel.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;

// n lanes of random symmetric positive definite covariances, estimates and true states.
struct RandomLanes {
  std::size_t n;
  std::array<std::vector<float>, kCovEntries> p;
  std::array<std::vector<double>, 4> x, xh;
  std::array<std::vector<float>, 4> z;  // the kernel's normals are single precision
  std::vector<double> run;
  explicit RandomLanes(std::size_t lanes, unsigned seed) : n(lanes), run(lanes, 1.0) {
    std::mt19937_64 gen(seed);
    std::normal_distribution<double> normal;
    for (auto& e : p) e.resize(n);
    for (int d = 0; d < 4; ++d) {
      x[d].resize(n);
      xh[d].resize(n);
      z[d].resize(n);
    }
    for (std::size_t l = 0; l < n; ++l) {
      Eigen::Matrix4d a;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a(r, c) = 0.05 * normal(gen);
      set(l, a * a.transpose() + 1e-4 * Eigen::Matrix4d::Identity());
      for (int d = 0; d < 4; ++d) {
        xh[d][l] = normal(gen);
        x[d][l] = xh[d][l] + 0.1 * normal(gen);
        z[d][l] = static_cast<float>(normal(gen));
      }
    }
  }
  Cov get(std::size_t l) const {
    Cov c(4, 4);
    for (int r = 0; r < 4; ++r)
      for (int s = 0; s < 4; ++s) c(r, s) = p[cov_entry(r, s)][l];
    return c;
  }
  void set(std::size_t l, const Cov& c) {
    for (int r = 0; r < 4; ++r)
      for (int s = r; s < 4; ++s) p[cov_entry(r, s)][l] = static_cast<float>(c(r, s));
  }
  std::array<float*, kCovEntries> ptrs() {
    std::array<float*, kCovEntries> q;
    for (int k = 0; k < kCovEntries; ++k) q[k] = p[k].data();
    return q;
  }
};

RobotDynamics unicycle() {
  static const Scenario sc = load_scenario_text(scenario_yaml(), "fixture.yaml");
  return RobotDynamics(sc);
}

TEST(CovarianceLanes, EntryIndexCoversTheUpperTriangleOnce) {
  std::vector<int> seen(kCovEntries, 0);
  for (int r = 0; r < 4; ++r)
    for (int c = r; c < 4; ++c) ++seen[static_cast<std::size_t>(cov_entry(r, c))];
  for (int k = 0; k < kCovEntries; ++k) EXPECT_EQ(seen[static_cast<std::size_t>(k)], 1) << k;
  EXPECT_EQ(cov_entry(3, 1), cov_entry(1, 3));
}

TEST(CovarianceLanes, PredictionIsFPFtPlusQAtEachLanesOwnEstimate) {
  const RobotDynamics dyn = unicycle();
  RandomLanes L(37, 1);
  const std::vector<Cov> before = [&] {
    std::vector<Cov> v;
    for (std::size_t l = 0; l < L.n; ++l) v.push_back(L.get(l));
    return v;
  }();
  L.run[5] = 0.0;  // a frozen lane keeps its covariance
  auto p = L.ptrs();
  std::vector<double> cos_e3(L.n), sin_e3(L.n);
  for (std::size_t l = 0; l < L.n; ++l) {
    cos_e3[l] = std::cos(L.xh[3][l]);
    sin_e3[l] = std::sin(L.xh[3][l]);
  }
  predict_covariance_lanes(L.n, L.xh[2].data(), cos_e3.data(), sin_e3.data(), p.data(), L.run.data(),
                           dyn.dt_s(), dyn.process_covariance()(0, 0));
  for (std::size_t l = 0; l < L.n; ++l) {
    Cov expected = before[l];
    if (l != 5) {
      const double est[4] = {L.xh[0][l], L.xh[1][l], L.xh[2][l], L.xh[3][l]};
      covariance_predict(expected, dyn.transition_jacobian(est), dyn.process_covariance());
    }
    // Single precision: a few float roundings (6e-8 each) of entries up to ~0.1.
    EXPECT_LT((L.get(l) - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff()) << "lane " << l;
  }
}

TEST(CovarianceLanes, UpdateIsTheKalmanGainAndPosterior) {
  for (const double sigma : {0.2, 0.03, 1e-3}) {
    RandomLanes L(29, 2);
    L.run[3] = 0.0;
    RandomLanes ref = L;
    auto p = L.ptrs();
    double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
    const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
    const float* z[4] = {L.z[0].data(), L.z[1].data(), L.z[2].data(), L.z[3].data()};
    update_covariance_lanes(L.n, e, x, z, p.data(), L.run.data(), full_measurement(4, sigma, 1));
    for (std::size_t l = 0; l < L.n; ++l) {
      Cov P = ref.get(l);
      // The update cancels to a fraction of the prior, so compare on the prior's scale; the
      // lanes run in single precision (6e-8 per rounding).
      const double scale = P.cwiseAbs().maxCoeff();
      Eigen::Vector4d xh(ref.xh[0][l], ref.xh[1][l], ref.xh[2][l], ref.xh[3][l]);
      if (l != 3) {
        const Cov K = covariance_update(P, sigma);
        Eigen::Vector4d innov;
        for (int d = 0; d < 4; ++d) innov[d] = ref.x[d][l] + sigma * ref.z[d][l] - ref.xh[d][l];
        xh += K * innov;
      }
      EXPECT_LT((L.get(l) - P).cwiseAbs().maxCoeff(), 2e-6 * scale) << "lane " << l << " sigma " << sigma;
      // The solve with S = P + sigma^2 I loses S's condition number (about 500 at sigma = 1e-3,
      // under 50 at the scenarios' sensors) times the float rounding.
      const double e_tol = sigma < 0.01 ? 1e-5 : 1e-6;
      for (int d = 0; d < 4; ++d) EXPECT_NEAR(L.xh[d][l], xh[d], e_tol) << "lane " << l << " d " << d;
    }
  }
}

// The linear robot's 2x2 filter in the corner of the 4x4 layout (the validation's robots):
// prediction with its constant F and the padded update agree with the 2x2 Eigen filter, and
// the padding stays zero.
TEST(CovarianceLanes, LinearRobotsFilterInTheCornerOfTheLayout) {
  const Scenario sc = load_scenario_text(scenario_yaml({{"model", "linear2d"}, {"initial_state", "[1.0, 1.0]"}}),
                                         "fixture.yaml");
  const RobotDynamics dyn(sc);
  RandomLanes L(13, 4);
  std::vector<Cov> expected;
  for (std::size_t l = 0; l < L.n; ++l) {
    Cov c = L.get(l).topLeftCorner(2, 2);
    Cov padded = Cov::Zero(4, 4);
    padded.topLeftCorner(2, 2) = c;
    L.set(l, padded);
    expected.push_back(c);
  }
  const double zero[4] = {0, 0, 0, 0};
  const Cov F = dyn.transition_jacobian(zero);
  ASSERT_EQ(F.rows(), 2);
  const double f[2][2] = {{F(0, 0), F(0, 1)}, {F(1, 0), F(1, 1)}};
  auto p = L.ptrs();
  predict_covariance_lanes_linear(L.n, p.data(), L.run.data(), f, dyn.process_covariance()(0, 0));
  const double sigma = 0.2;
  RandomLanes ref = L;
  double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
  const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
  const float* z[4] = {L.z[0].data(), L.z[1].data(), L.z[2].data(), L.z[3].data()};
  update_covariance_lanes(L.n, e, x, z, p.data(), L.run.data(), full_measurement(4, sigma, 1));
  for (std::size_t l = 0; l < L.n; ++l) {
    Cov P = expected[l];
    covariance_predict(P, F, dyn.process_covariance());
    EXPECT_LT((ref.get(l).topLeftCorner(2, 2) - P).cwiseAbs().maxCoeff(), 1e-6 * P.cwiseAbs().maxCoeff()) << "lane " << l;
    const Cov K = covariance_update(P, sigma);
    Eigen::Vector2d xh(ref.xh[0][l], ref.xh[1][l]);
    Eigen::Vector2d innov(ref.x[0][l] + sigma * ref.z[0][l] - ref.xh[0][l],
                          ref.x[1][l] + sigma * ref.z[1][l] - ref.xh[1][l]);
    xh += K * innov;
    const Cov got = L.get(l);
    EXPECT_LT((got.topLeftCorner(2, 2) - P).cwiseAbs().maxCoeff(), 2e-6 * P.cwiseAbs().maxCoeff()) << "lane " << l;
    EXPECT_EQ(got.bottomRows(2).cwiseAbs().maxCoeff(), 0.0) << "lane " << l;
    EXPECT_EQ(got.rightCols(2).cwiseAbs().maxCoeff(), 0.0) << "lane " << l;
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(L.xh[d][l], xh[d], 1e-6) << "lane " << l;
    for (int d = 2; d < 4; ++d) EXPECT_EQ(L.xh[d][l], ref.xh[d][l]) << "lane " << l;
  }
}

// Single precision over a whole mission: 16 lanes run 12,000 steps of the unicycle's filter
// (prediction every step at a slowly turning heading and varying speed, a measurement every other
// step, odometry and localization alternating every 1,500 steps) beside the double-precision
// textbook filter fed the same estimates and innovations. The covariance stays within 1e-4 of the
// reference relative to its size and positive definite, and the correction within a micrometre:
// the filter is contractive, so roundings do not accumulate. The trigger compares P with Q_i to
// 1e-4 absolute and positions to 3 mm, thousands of times coarser.
TEST(CovarianceLanes, SinglePrecisionFilterTracksTheDoubleOneOverAMission) {
  const RobotDynamics dyn = unicycle();
  constexpr std::size_t n = 16;
  RandomLanes L(n, 7);
  std::vector<Cov> ref;
  for (std::size_t l = 0; l < n; ++l) {
    const Cov q = 1e-4 * Cov::Identity(4, 4);
    L.set(l, q);
    ref.push_back(L.get(l));  // the float-rounded start, so both start equal
  }
  std::vector<double> cos_e3(n), sin_e3(n);
  double worst_p = 0.0, worst_e = 0.0, min_eigen = 1.0;
  for (int t = 0; t < 12000; ++t) {
    for (std::size_t l = 0; l < n; ++l) {
      L.xh[2][l] = 0.3 + 0.2 * std::sin(1e-3 * t + static_cast<double>(l));  // speed
      L.xh[3][l] = 0.5 * std::sin(2e-4 * t) + 0.4 * static_cast<double>(l);   // heading
      cos_e3[l] = std::cos(L.xh[3][l]);
      sin_e3[l] = std::sin(L.xh[3][l]);
    }
    auto p = L.ptrs();
    predict_covariance_lanes(n, L.xh[2].data(), cos_e3.data(), sin_e3.data(), p.data(), L.run.data(), dyn.dt_s(),
                             dyn.process_covariance()(0, 0));
    for (std::size_t l = 0; l < n; ++l) {
      const double est[4] = {L.xh[0][l], L.xh[1][l], L.xh[2][l], L.xh[3][l]};
      covariance_predict(ref[l], dyn.transition_jacobian(est), dyn.process_covariance());
    }
    if (t % 2 == 1) {
      const double sigma = (t / 1500) % 2 == 0 ? 0.2 : 0.03;
      std::vector<std::array<double, 4>> before(n);
      for (std::size_t l = 0; l < n; ++l)
        for (int d = 0; d < 4; ++d) {
          L.x[d][l] = L.xh[d][l] + 0.05 * std::sin(0.7 * t + d + 3.0 * static_cast<double>(l));
          L.z[d][l] = static_cast<float>(std::cos(1.3 * t + 5.0 * d + static_cast<double>(l)));
          before[l][static_cast<std::size_t>(d)] = L.xh[d][l];
        }
      double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
      const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
      const float* z[4] = {L.z[0].data(), L.z[1].data(), L.z[2].data(), L.z[3].data()};
      update_covariance_lanes(n, e, x, z, p.data(), L.run.data(), full_measurement(4, sigma, 1));
      for (std::size_t l = 0; l < n; ++l) {
        const Cov K = covariance_update(ref[l], sigma);
        Eigen::Vector4d innov;
        for (int d = 0; d < 4; ++d)
          innov[d] = L.x[d][l] + sigma * L.z[d][l] - before[l][static_cast<std::size_t>(d)];
        const Eigen::Vector4d correction = K * innov;
        for (int d = 0; d < 4; ++d)
          worst_e = std::max(worst_e, std::abs(L.xh[d][l] - before[l][static_cast<std::size_t>(d)] - correction[d]));
      }
    }
    for (std::size_t l = 0; l < n; ++l) {
      const Cov got = L.get(l);
      worst_p = std::max(worst_p, (got - ref[l]).cwiseAbs().maxCoeff() / ref[l].cwiseAbs().maxCoeff());
      min_eigen = std::min(min_eigen, Eigen::SelfAdjointEigenSolver<Cov>(got).eigenvalues().minCoeff());
    }
  }
  EXPECT_LT(worst_p, 1e-4);
  EXPECT_LT(worst_e, 1e-6);
  EXPECT_GT(min_eigen, 0.0);
}

TEST(CovarianceLanes, ExactMeasurementIsTakenAsIs) {
  RandomLanes L(9, 3);
  auto p = L.ptrs();
  double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
  const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
  const float* z[4] = {L.z[0].data(), L.z[1].data(), L.z[2].data(), L.z[3].data()};
  update_covariance_lanes(L.n, e, x, z, p.data(), L.run.data(), full_measurement(4, 0.0, 1));
  for (std::size_t l = 0; l < L.n; ++l) {
    EXPECT_EQ(L.get(l).cwiseAbs().maxCoeff(), 0.0);
    for (int d = 0; d < 4; ++d) EXPECT_EQ(L.xh[d][l], L.x[d][l]);
  }
}

TEST(CovarianceLanes, TriggerNeedsBothConditionsAndARunningLane) {
  const Cov q = 1e-3 * Cov::Identity(4, 4);
  RandomLanes L(4, 4);
  for (std::size_t l = 0; l < 4; ++l) L.set(l, q);
  L.xh[0] = {1.0, 1.0, 1.3, 1.0};  // lane 2 is 0.3 m from the waypoint (1, 1)
  L.xh[1] = {1.0, 1.0, 1.0, 1.0};
  Cov off = q;
  off(0, 3) = off(3, 0) = q(0, 0) + 2e-4;  // lane 1: one entry 2e-4 from Q
  L.set(1, off);
  L.run[3] = 0.0;
  std::vector<unsigned char> stop(4, 7);
  auto p = L.ptrs();
  const std::size_t k = trigger_lanes(4, L.xh[0].data(), L.xh[1].data(), p.data(), L.run.data(), q,
                                      full_measurement(4, 1.0, 1), 1e-4,
                                      1.0, 1.0, 0.05 * 0.05, stop.data());
  EXPECT_EQ(k, 1u);
  EXPECT_EQ(std::vector<unsigned char>(stop), (std::vector<unsigned char>{1, 0, 0, 0}));
}

// A position-only localization compares only the position block: a lane far off Q in its heading
// variance triggers, one off by 2e-4 in the position covariance does not.
TEST(CovarianceLanes, TriggerComparesOnlyTheMeasuredBlock) {
  const Cov q = 1e-3 * Cov::Identity(4, 4);
  RandomLanes L(3, 4);
  for (std::size_t l = 0; l < 3; ++l) L.set(l, q);
  L.xh[0] = {1.0, 1.0, 1.0};
  L.xh[1] = {1.0, 1.0, 1.0};
  Cov heading = q;
  heading(3, 3) = 0.5;
  heading(0, 3) = heading(3, 0) = 0.01;
  L.set(0, heading);
  Cov position = q;
  position(0, 1) = position(1, 0) = 2e-4;
  L.set(1, position);
  MeasurementModel gnss = full_measurement(4, 0.03, 1);
  gnss.measured = {true, true, false, false};
  std::vector<unsigned char> stop(3, 7);
  auto p = L.ptrs();
  EXPECT_EQ(trigger_lanes(3, L.xh[0].data(), L.xh[1].data(), p.data(), L.run.data(), q, gnss, 1e-4, 1.0, 1.0,
                          0.05 * 0.05, stop.data()),
            2u);
  EXPECT_EQ(stop, (std::vector<unsigned char>{1, 0, 1}));
  // Measuring everything, the heading's deviation blocks lane 0.
  EXPECT_EQ(trigger_lanes(3, L.xh[0].data(), L.xh[1].data(), p.data(), L.run.data(), q, full_measurement(4, 0.03, 1),
                          1e-4, 1.0, 1.0, 0.05 * 0.05, stop.data()),
            1u);
  EXPECT_EQ(stop, (std::vector<unsigned char>{0, 0, 1}));
}

// Both conditions are strict (docs/semantics.md): a squared distance equal to eps_mean^2 or a
// deviation equal to eps_var does not fire. Every number here is exact in binary: the waypoint
// (1, 1), eps_mean = 0.5 (eps2 = 0.25), eps_var = 0.25, Q = 0.
TEST(CovarianceLanes, TriggerIsStrictInBothConditions) {
  const Cov q = Cov::Zero(4, 4);
  RandomLanes L(4, 4);
  for (std::size_t l = 0; l < 4; ++l) L.set(l, q);
  L.xh[0] = {1.5, 1.25, 1.25, 1.0};  // lane 0 at exactly eps_mean from the waypoint
  L.xh[1] = {1.0, 1.0, 1.0, 1.5};    // lane 3 too, along x2
  Cov at_eps = q;
  at_eps(1, 2) = at_eps(2, 1) = 0.25;  // lane 1: one entry exactly eps_var from Q
  L.set(1, at_eps);
  Cov below = q;
  below(1, 2) = below(2, 1) = 0.125;  // lane 2: inside both
  L.set(2, below);
  std::vector<unsigned char> stop(4, 7);
  auto p = L.ptrs();
  const std::size_t k =
      trigger_lanes(4, L.xh[0].data(), L.xh[1].data(), p.data(), L.run.data(), q, full_measurement(4, 1.0, 1), 0.25,
                    1.0, 1.0, 0.25, stop.data());
  EXPECT_EQ(k, 1u);
  EXPECT_EQ(std::vector<unsigned char>(stop), (std::vector<unsigned char>{0, 0, 1, 0}));
}

// A lane's arithmetic is its own: n particles in one call give, bit for bit, what each particle
// gives alone (lane compaction, padding, vector width and, above kTileParticles, the tiles do not
// matter), and the belief's shared state (sensor clock, step counter) ends where the longest
// single run ends.
TEST(CovarianceLanes, KernelGivesEachParticleWhatItGetsAlone) {
  const Scenario sc = load_scenario_text(scenario_yaml(), "fixture.yaml");
  const SimulationSetup setup(sc);
  static_assert(3 * kTileParticles < 5000, "the second case must span several tiles");
  for (const std::size_t n : {std::size_t{41}, std::size_t{5000}}) {
    SCOPED_TRACE(n);
    const std::size_t stride = n > 100 ? 37 : 1;
    auto belief = [&](std::size_t size) {
      BeliefParticles b;
      b.resize(4, size);
      b.P = setup.chain.law(1).q;
      b.set_per_particle_covariance(b.P);
      b.nominal = setup.chain.law(1).belief_mean;
      return b;
    };
    BeliefParticles all = belief(n);
    std::mt19937_64 gen(5);
    std::normal_distribution<double> normal;
    for (std::size_t k = 0; k < n; ++k)
      for (int d = 0; d < 4; ++d) {
        all.xh[d][k] = setup.chain.law(1).belief_mean[static_cast<std::size_t>(d)];
        all.x[d][k] = all.xh[d][k] + 0.02 * normal(gen);
      }
    const BeliefParticles start = all;
    LawPhase ph;
    ph.law = 2;
    ph.wx = sc.waypoints[1].x_m;
    ph.wy = sc.waypoints[1].y_m;
    ph.on_after_steps = 0;
    ph.q_target = &setup.chain.law(2).q;
    const RandomStream proc(StreamKey{9, 1, 1, 1}, StreamPurpose::process);
    const RandomStream meas(StreamKey{9, 1, 1, 1}, StreamPurpose::measurement);
    std::vector<std::uint32_t> active(n);
    for (std::size_t k = 0; k < n; ++k) active[k] = static_cast<std::uint32_t>(k);
    ParticleLedger ledger;
    ledger.reset(n);
    std::uint64_t step = 0;
    setup.simulator.run(all, ph, proc, meas, step, active, ledger, nullptr);
    std::uint64_t longest = 0;
    int clock_of_longest = -1;
    for (std::size_t k = 0; k < n; k += stride) {
      // The same particle in the same slot (its random numbers are keyed by slot), alone.
      BeliefParticles one = start;
      std::vector<std::uint32_t> only = {static_cast<std::uint32_t>(k)};
      ParticleLedger lk;
      lk.reset(n);
      std::uint64_t s = 0;
      setup.simulator.run(one, ph, proc, meas, s, only, lk, nullptr);
      EXPECT_EQ(lk.steps_total[k], ledger.steps_total[k]) << "particle " << k;
      EXPECT_EQ(lk.collided[k], ledger.collided[k]) << "particle " << k;
      for (int d = 0; d < 4; ++d) EXPECT_EQ(one.xh[d][k], all.xh[d][k]) << "particle " << k;
      for (int e = 0; e < kCovEntries; ++e) EXPECT_EQ(one.p[e][k], all.p[e][k]) << "particle " << k;
      if (s > longest) {
        longest = s;
        clock_of_longest = one.steps_since_measurement;
      }
    }
    EXPECT_GE(step, longest);
    if (stride == 1) {
      EXPECT_EQ(step, longest);
      EXPECT_EQ(all.steps_since_measurement, clock_of_longest);
    }
    // Every particle's steps were counted once: the law ran as long as its longest particle.
    std::uint32_t most = 0;
    for (std::size_t k = 0; k < n; ++k) most = std::max(most, ledger.steps_total[k]);
    EXPECT_EQ(step, most);
  }
}

}  // namespace
}  // namespace tradeoff
