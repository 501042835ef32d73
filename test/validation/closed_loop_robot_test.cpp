// Closed-loop validation on cases with known answers: zero noise (certain outcomes, the exact
// deterministic energy), one step beside a half-plane (the normal tail), the action draw, and
// bit-identical results for any thread count.
#include "validation/closed_loop_robot.h"

#include <cmath>
#include <iostream>
#include <map>
#include <gtest/gtest.h>
#include <sstream>

#include "../abstraction/scenario_fixtures.h"
#include "abstraction/belief_particles.h"
#include "abstraction/law_simulator.h"
#include "abstraction/mdp_builder.h"
#include "abstraction/random_stream.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "solver/policy.h"
#include "solver/reference_schedules.h"
#include "solver/schedule.h"
#include "validation/monte_carlo.h"
#include "validation/validation_files.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;
using testing::wall_ahead_yaml;

BuildOptions quiet_build() {
  BuildOptions o;
  o.threads = 1;
  o.show_progress = false;
  return o;
}

Schedule reference(const TriangularMdp& mdp, bool on) {
  return schedule_from_policy(mdp, Policy::deterministic(mdp, on ? sigma_on_choices(mdp) : sigma_off_choices(mdp)));
}

Scenario noiseless() {
  Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{particles: 20, seed: 1}"}}), "fixture.yaml");
  sc.sigma_w = 0.0;
  sc.odometry.sigma = 0.0;
  sc.modules[0].sensor.sigma = 0.0;
  return sc;
}

TEST(DrawAction, FollowsTheCumulativeDistributionInColumnOrder) {
  Schedule s(2);
  s.set_probability(1, 0, Action::off, 0.25);
  s.set_probability(1, 0, Action::sbo, 0.75);
  EXPECT_EQ(draw_action(s, 1, 0, 1e-9), Action::off);
  EXPECT_EQ(draw_action(s, 1, 0, 0.25), Action::off);
  EXPECT_EQ(draw_action(s, 1, 0, 0.2500001), Action::sbo);
  EXPECT_EQ(draw_action(s, 1, 0, 1.0), Action::sbo);
  EXPECT_THROW(draw_action(s, 0, 0, 0.5), InputError);  // all zero
}

// Without noise, sigma_off drives the noise-free chain: it reaches the target surely, never
// collides, and costs exactly base power x sum_i Delta t_i with no localization energy.
TEST(ClosedLoopRobot, ZeroNoiseSigmaOffIsCertainAndCostsTheDeterministicEnergy) {
  const Scenario sc = noiseless();
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  const RobotOutcome out = simulate_robot(sc, setup, reference(mdp, false), 7, 0);
  EXPECT_TRUE(out.reached_target);
  EXPECT_FALSE(out.collided);
  std::uint64_t steps = 0;
  for (int i = 1; i <= sc.waypoint_count(); ++i) steps += setup.chain.law(i).delta_steps;
  EXPECT_EQ(out.steps_total, steps);
  EXPECT_EQ(out.steps_on, 0u);
  EXPECT_EQ(out.energy_loc_j(sc), 0.0);
  EXPECT_NEAR(out.energy_j(sc), sc.base_power_w * sc.dt_s * static_cast<double>(steps), 1e-9);

  MonteCarloOptions mc;
  mc.runs = 50;
  const Schedule off = reference(mdp, false);
  const ValidationResult r = run_monte_carlo(sc, setup, off, evaluate_schedule(mdp, off), mc);
  EXPECT_EQ(r.targ_count, 50u);
  EXPECT_EQ(r.p_targ.estimate, 1.0);
  EXPECT_EQ(r.energy_j.half_width(), 0.0);
  EXPECT_TRUE(r.outside_interval().empty()) << validation_table({r});
}

// sigma_on without noise follows the nominal on-chain, so it reaches the target surely and its
// time matches the MDP's prediction (every law ends by its trigger at the nominal step).
TEST(ClosedLoopRobot, ZeroNoiseSigmaOnMatchesThePrediction) {
  const Scenario sc = noiseless();
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  const Schedule on = reference(mdp, true);
  const RobotOutcome out = simulate_robot(sc, setup, on, 7, 3);
  const ObjectiveValues predicted = evaluate_schedule(mdp, on);
  EXPECT_TRUE(out.reached_target);
  EXPECT_EQ(predicted.p_targ, 1.0);
  EXPECT_EQ(out.steps_on, out.steps_total);
  EXPECT_NEAR(out.duration_s(sc), predicted.duration_s, 1e-9);
  EXPECT_NEAR(out.energy_j(sc), predicted.energy_j, 1e-9);
  EXPECT_NEAR(out.energy_loc_j(sc), predicted.energy_loc_j, 1e-9);
}

// The colliding step is counted, as in the MDP (docs/semantics.md): a robot starting at 1 m/s
// toward a wall 0.02 m ahead is inside it after its first step (x1 = 1.03125 m, no noise). Under
// sigma_on it collides in that step with localization on (1 step, 42 W + 8 W for dt = 0.03125 s
// = 1.5625 J), under sigma_off with it off (1.3125 J); either way its run ends there.
TEST(ClosedLoopRobot, ACollidingStepIsCountedInDurationAndEnergy) {
  Scenario sc = load_scenario_text(wall_ahead_yaml(), "wall-ahead.yaml");
  sc.sigma_w = 0.0;
  sc.odometry.sigma = 0.0;
  sc.modules[0].sensor.sigma = 0.0;
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "sigma_on" : "sigma_off");
    const RobotOutcome out = simulate_robot(sc, setup, reference(mdp, on), 7, 0);
    EXPECT_TRUE(out.collided);
    EXPECT_FALSE(out.reached_target);
    EXPECT_EQ(out.final_i, 0);
    EXPECT_EQ(out.steps_total, 1u);
    EXPECT_EQ(out.steps_on, on ? 1u : 0u);
    EXPECT_EQ(out.steps_boot, 0u);
    EXPECT_EQ(out.duration_s(sc), 0.03125);
    EXPECT_EQ(out.energy_j(sc), on ? 1.5625 : 1.3125);
  }
}

// One integration step of the linear system whose waypoint is where it stands: the position
// after the step is x0 + sigma_w sqrt(dt) xi, so P_coll for the half-plane x > x0 + d is
// 1 - Phi(d / (sigma_w sqrt(dt))) (the same case as the abstraction's test, here in closed loop).
TEST(ClosedLoopRobot, HalfPlaneCollisionMatchesTheClosedForm) {
  const double sigma_w = 0.1, dt = 1.0, d = 0.0842;
  Scenario sc = load_scenario_text(
      scenario_yaml({{"model", "linear2d"},
                     {"dt", "1.0"},
                     {"odometry", "{sigma: 0.2, rate_hz: 0.5}"},
                     {"localization", "{sigma: 0.03, rate_hz: 0.5}"},
                     {"controller", "{eps_mean_m: 100, eps_var: 1000, timeout_s: 100, reach_radius_m: 50}"},
                     {"obstacles", "[{polygon: [[5.0842, 0.1], [9.9, 0.1], [9.9, 9.9], [5.0842, 9.9]]}]"},
                     {"initial_state", "[5.0, 5.0]"},
                     {"waypoints", "[[5.0, 5.0]]"},
                     {"target", "[[4.0, 4.0], [5.05, 4.0], [5.05, 6.0], [4.0, 6.0]]"},
                     {"abstraction", "{particles: 100, seed: 9}"}}),
      "halfplane.yaml");
  sc.sigma_w = sigma_w;
  const SimulationSetup setup(sc);
  ASSERT_EQ(setup.chain.law(1).delta_steps, 1);
  Schedule s(1);
  s.set_probability(0, 0, Action::off, 1.0);
  s.set_probability(1, 0, Action::end, 1.0);
  s.set_probability(1, 1, Action::end, 1.0);
  MonteCarloOptions mc;
  mc.runs = 40000;
  mc.threads = 2;
  mc.seed = 11;
  const ValidationResult r = run_monte_carlo(sc, setup, s, ObjectiveValues{}, mc);
  const double p = 0.5 * std::erfc(d / (sigma_w * std::sqrt(dt)) / std::sqrt(2.0));
  const double se = std::sqrt(p * (1 - p) / mc.runs);
  EXPECT_NEAR(r.p_coll.estimate, p, 4 * se) << "closed form " << p;
  EXPECT_TRUE(r.p_coll.contains(p) || std::abs(r.p_coll.estimate - p) < 4 * se);
  EXPECT_NEAR(r.duration_s.estimate, dt, 1e-12);  // one step, collided or not
  EXPECT_EQ(r.duration_s.half_width(), 0.0);
}

// The abstraction resamples every belief back to N after each law; the closed loop never does.
// A product of resampled survival fractions is an unbiased estimate at any N, so the mean of
// sigma_off's predictions over many abstraction seeds at only 40 particles per belief must meet
// the closed loop's frequencies (a resampler that favoured some survivors, or lost one, would
// move it). Both sides are Monte Carlo; the tolerance is four combined standard errors.
TEST(ClosedLoopRobot, SigmaOffPredictionIsUnbiasedAtFewParticles) {
  const int seeds = 150;
  const std::string waypoints = "[[1.6, 1.3], [2.2, 1.6], [2.6, 1.9], [3.1, 2.4], [3.6, 2.7], [4.0, 3.0]]";
  auto scenario = [&](int seed) {
    return load_scenario_text(scenario_yaml({{"abstraction", "{particles: 40, seed: " + std::to_string(seed) + "}"},
                                             {"sigma_w", "0.15"},
                                             {"waypoints", waypoints}}),
                              "fixture.yaml");
  };
  double sum_targ = 0, sum_targ2 = 0, sum_coll = 0, sum_coll2 = 0;
  Schedule off(6);  // the waypoints above
  for (int seed = 1; seed <= seeds; ++seed) {
    const TriangularMdp mdp = build_mdp(scenario(seed), quiet_build());
    off = reference(mdp, false);
    const ObjectiveValues v = evaluate_schedule(mdp, off);
    sum_targ += v.p_targ;
    sum_targ2 += v.p_targ * v.p_targ;
    sum_coll += v.p_coll;
    sum_coll2 += v.p_coll * v.p_coll;
  }
  const double mean_targ = sum_targ / seeds, mean_coll = sum_coll / seeds;
  const double se_targ = std::sqrt((sum_targ2 / seeds - mean_targ * mean_targ) / (seeds - 1));
  const double se_coll = std::sqrt((sum_coll2 / seeds - mean_coll * mean_coll) / (seeds - 1));

  const Scenario sc = scenario(1);
  const SimulationSetup setup(sc);
  MonteCarloOptions mc;
  mc.runs = 40000;
  mc.threads = 2;
  mc.seed = 5;
  const ValidationResult r = run_monte_carlo(sc, setup, off, ObjectiveValues{}, mc);
  const double pt = r.p_targ.estimate, pc = r.p_coll.estimate;
  ASSERT_GT(pc, 0.1) << "the case needs collisions on several laws";
  ASSERT_GT(pt, 0.1);
  const double tol_targ = 4 * std::hypot(se_targ, std::sqrt(pt * (1 - pt) / mc.runs));
  const double tol_coll = 4 * std::hypot(se_coll, std::sqrt(pc * (1 - pc) / mc.runs));
  EXPECT_NEAR(mean_targ, pt, tol_targ);
  EXPECT_NEAR(mean_coll, pc, tol_coll);
  std::cout << "sigma_off over " << seeds << " abstractions at N = 40: P_targ " << mean_targ << " +- " << se_targ
            << ", P_coll " << mean_coll << " +- " << se_coll << "; closed loop: " << pt << ", " << pc << "\n";
}

// One on-law of one robot is the abstraction's LawSimulator for one particle with its own
// covariance (the filter linearized at its own estimate), on the validation's streams.
TEST(ClosedLoopRobot, OneOnLawEqualsTheLawSimulatorWithOneSlot) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"waypoints", "[[2.0, 1.6]]"}, {"target", "[[1.5, 1.0], [2.5, 1.0], [2.5, 2.0], [1.5, 2.0]]"},
                     {"abstraction", "{particles: 20, seed: 1}"}}),
      "one-law.yaml");
  const SimulationSetup setup(sc);
  Schedule s(1);
  s.set_probability(0, 0, Action::on, 1.0);
  s.set_probability(1, 0, Action::end, 1.0);
  s.set_probability(1, 1, Action::end, 1.0);
  for (std::uint64_t run = 0; run < 20; ++run) {
    const RobotOutcome out = simulate_robot(sc, setup, s, 5, run);
    BeliefParticles b;
    b.resize(setup.dynamics.dim(), 1);
    for (int d = 0; d < b.dim; ++d) b.x[d][0] = b.xh[d][0] = setup.chain.initial[d];
    b.P = Cov::Zero(b.dim, b.dim);
    b.set_per_particle_covariance(b.P);
    b.nominal = setup.chain.initial;
    b.stream_offset = static_cast<std::uint32_t>(run);
    LawPhase ph;
    ph.law = 1;
    ph.wx = sc.waypoints[0].x_m;
    ph.wy = sc.waypoints[0].y_m;
    ph.on_after_steps = 0;
    ph.q_target = &setup.chain.law(1).q;
    const RandomStream proc(StreamKey{5, 0, 0, kValidationProcessCode}, StreamPurpose::validation);
    const RandomStream meas(StreamKey{5, 0, 0, kValidationMeasurementCode}, StreamPurpose::validation);
    std::vector<std::uint32_t> active = {0};
    ParticleLedger ledger;
    ledger.reset(1);
    std::uint64_t step = 0, timeouts = 0;
    setup.simulator.run(b, ph, proc, meas, step, active, ledger, &timeouts);
    EXPECT_EQ(out.steps_total, ledger.steps_total[0]) << "run " << run;
    EXPECT_EQ(out.collided, ledger.collided[0] != 0) << "run " << run;
    EXPECT_EQ(out.timeouts, timeouts) << "run " << run;
  }
}

// A robot's outcome is a function of (seed, run index) alone: simulated by itself it ends
// exactly as inside a block, whatever the other robots of the block drew (a randomized
// schedule splits the block into groups at every decision point). Unicycle and linear robot.
TEST(ClosedLoopRobot, ARobotAloneEqualsTheSameRobotInABlock) {
  for (const char* model : {"unicycle", "linear2d"}) {
    SCOPED_TRACE(model);
    std::map<std::string, std::string> keys = {
        {"waypoints", "[[2.0, 1.6], [2.5, 2.2], [3.0, 2.4], [3.5, 2.7], [4.0, 3.0]]"},
        {"abstraction", "{particles: 40, seed: 1}"}, {"sigma_w", "0.1"}};
    if (std::string(model) == "linear2d") {
      keys["model"] = "linear2d";
      keys["initial_state"] = "[1.0, 1.0]";
    }
    const Scenario sc = load_scenario_text(scenario_yaml(keys), "fixture.yaml");
    const SimulationSetup setup(sc);
    const TriangularMdp mdp = build_mdp(sc, quiet_build());
    Schedule mix(mdp.waypoints());  // every offered action equally likely
    for (int i = 0; i <= mdp.waypoints(); ++i)
      for (int j = 0; j <= i; ++j) {
        const auto& offered = mdp.state(mdp.decision_state(i, j)).choices;
        for (const Choice& c : offered) mix.set_probability(i, j, c.action, 1.0 / static_cast<double>(offered.size()));
      }
    const std::uint64_t first = 100;
    const std::vector<RobotOutcome> block = simulate_robots(sc, setup, mix, 3, first, 64);
    std::size_t on_steps = 0, boot_steps = 0;
    for (std::size_t r = 0; r < block.size(); ++r) {
      const RobotOutcome alone = simulate_robot(sc, setup, mix, 3, first + r);
      EXPECT_EQ(alone.steps_total, block[r].steps_total) << "run " << first + r;
      EXPECT_EQ(alone.steps_boot, block[r].steps_boot) << "run " << first + r;
      EXPECT_EQ(alone.steps_on, block[r].steps_on) << "run " << first + r;
      EXPECT_EQ(alone.collided, block[r].collided) << "run " << first + r;
      EXPECT_EQ(alone.reached_target, block[r].reached_target) << "run " << first + r;
      EXPECT_EQ(alone.final_i, block[r].final_i) << "run " << first + r;
      on_steps += block[r].steps_on;
      boot_steps += block[r].steps_boot;
    }
    EXPECT_GT(on_steps, 0u);  // the mix really used every action
    EXPECT_GT(boot_steps, 0u);
  }
}

TEST(MonteCarlo, IsIdenticalForAnyThreadCount) {
  const Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{particles: 50, seed: 1}"}}), "fixture.yaml");
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  // A randomized schedule: an even mix of sigma_on and sigma_off wherever both act.
  const Schedule on = reference(mdp, true), off = reference(mdp, false);
  Schedule mix(mdp.waypoints());
  for (int i = 0; i <= mdp.waypoints(); ++i)
    for (int j = 0; j <= i; ++j)
      for (Action a : Schedule::kActions)
        mix.set_probability(i, j, a, 0.5 * on.probability(i, j, a) + 0.5 * off.probability(i, j, a));
  auto text = [&](unsigned threads) {
    MonteCarloOptions mc;
    mc.runs = 300;
    mc.threads = threads;
    mc.recorded_runs = 5;
    const ValidationResult r = run_monte_carlo(sc, setup, mix, ObjectiveValues{}, mc);
    std::ostringstream out;
    write_validation_json({r}, sc, out);
    write_trajectory_data(r, out);
    return out.str();
  };
  const std::string one = text(1);
  EXPECT_EQ(one, text(3));
  EXPECT_EQ(one, text(2));
}

// The recorded trajectory starts at x~_0 with localization on and shows every status a
// schedule with an sbo passes through.
TEST(ClosedLoopRobot, RecordsTrajectoriesWithTheLocalizationStatus) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"waypoints", "[[2.0, 1.6], [2.5, 2.2], [3.0, 2.4], [3.5, 2.7], [4.0, 3.0]]"},
                     {"abstraction", "{particles: 50, seed: 1}"}}),
      "fixture.yaml");
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  Schedule s = reference(mdp, false);
  // off at s_0^0, then sbo at s_1^0 if offered.
  if (setup.chain.sbo_target(1, setup.boot_steps) < 0) GTEST_SKIP() << "no sbo in this geometry";
  s.set_probability(1, 0, Action::off, 0.0);
  s.set_probability(1, 0, Action::sbo, 1.0);
  std::vector<TrajectoryPoint> trace;
  const RobotOutcome out = simulate_robot(sc, setup, s, 1, 0, &trace, 4);
  ASSERT_GT(trace.size(), 2u);
  EXPECT_EQ(trace.front().time_s, 0.0);
  EXPECT_EQ(trace.front().x_m, sc.initial_state[0]);
  bool seen[3] = {false, false, false};
  for (const TrajectoryPoint& p : trace) seen[static_cast<int>(p.status)] = true;
  EXPECT_TRUE(seen[0] && seen[1]) << "off and booting";
  if (!out.collided) {
    EXPECT_TRUE(seen[2]) << "on after the boot";
  }
  EXPECT_NEAR(trace.back().time_s, out.duration_s(sc), 1e-9);
  EXPECT_GT(out.steps_boot, 0u);
  EXPECT_LE(out.steps_boot, static_cast<std::uint64_t>(setup.boot_steps));
}

// The workspace figures mark where the recorded runs collided: a run's flag says whether it
// collided, and its last recorded point is where (the first position the collision check
// refuses). Without noise the wall-ahead robot is inside the wall after its first step, at
// x = 1.0 + 1 m/s x 0.03125 s; sigma_off on the noise-free fixture never collides.
TEST(MonteCarlo, MarksTheRecordedRunsThatCollidedAtTheirLastPoint) {
  MonteCarloOptions mc;
  mc.runs = 5;
  mc.recorded_runs = 3;
  {
    Scenario sc = load_scenario_text(wall_ahead_yaml(), "wall-ahead.yaml");
    sc.sigma_w = 0.0;
    sc.odometry.sigma = 0.0;
    sc.modules[0].sensor.sigma = 0.0;
    const SimulationSetup setup(sc);
    const TriangularMdp mdp = build_mdp(sc, quiet_build());
    const ValidationResult r = run_monte_carlo(sc, setup, reference(mdp, false), ObjectiveValues{}, mc);
    ASSERT_EQ(r.trajectories.size(), 3u);
    EXPECT_EQ(r.trajectory_collided, (std::vector<std::uint8_t>{1, 1, 1}));
    for (const auto& t : r.trajectories) {
      EXPECT_EQ(t.back().x_m, 1.03125);
      EXPECT_EQ(t.back().y_m, 1.0);
    }
  }
  {
    const Scenario sc = noiseless();
    const SimulationSetup setup(sc);
    const TriangularMdp mdp = build_mdp(sc, quiet_build());
    const ValidationResult r = run_monte_carlo(sc, setup, reference(mdp, false), ObjectiveValues{}, mc);
    EXPECT_EQ(r.trajectory_collided, (std::vector<std::uint8_t>{0, 0, 0}));
  }
  // With noise some runs collide and some do not: the flag agrees with the collision check at
  // the run's last point, run by run.
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"sigma_w", "0.08"}, {"abstraction", "{particles: 50, seed: 1}"}}), "fixture.yaml");
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet_build());
  mc.runs = 200;
  mc.recorded_runs = 200;
  const ValidationResult r = run_monte_carlo(sc, setup, reference(mdp, false), ObjectiveValues{}, mc);
  ASSERT_EQ(r.trajectory_collided.size(), 200u);
  std::size_t collided = 0;
  for (std::size_t k = 0; k < r.trajectories.size(); ++k) {
    const TrajectoryPoint& last = r.trajectories[k].back();
    EXPECT_EQ(r.trajectory_collided[k] != 0, setup.collision.collides(last.x_m, last.y_m)) << "run " << k;
    collided += r.trajectory_collided[k];
  }
  EXPECT_EQ(collided, r.coll_count);  // every run is recorded here
  EXPECT_GT(collided, 0u);
  EXPECT_LT(collided, 200u);
}

}  // namespace
}  // namespace tradeoff
