#include "abstraction/mdp_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "abstraction/mdp_json.h"
#include "abstraction/nominal_chain.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;
using testing::wall_ahead_yaml;

BuildOptions quiet(unsigned threads = 1) {
  BuildOptions o;
  o.threads = threads;
  o.show_progress = false;
  return o;
}

const Choice* find_choice(const MdpState& s, Action a) {
  for (const Choice& c : s.choices)
    if (c.action == a) return &c;
  return nullptr;
}

std::uint64_t count_to(const Choice& c, StateId s) {
  for (const Transition& t : c.transitions)
    if (t.target == s) return t.count;
  return 0;
}

TEST(NominalChain, SboTargetIsTheFirstLawWhoseDurationsExceedTheBootTime) {
  NominalChain chain;
  for (int steps : {3, 4, 2, 6}) {
    NominalLaw law;
    law.delta_steps = steps;
    chain.laws.push_back(law);
  }
  // Hand-computed: sums of Delta t from law i+1 on, first one strictly above T_boot = 5 steps.
  EXPECT_EQ(chain.sbo_target(0, 5), 2);   // 3, 7
  EXPECT_EQ(chain.sbo_target(1, 5), 3);   // 4, 6
  EXPECT_EQ(chain.sbo_target(2, 5), 4);   // 2, 8
  EXPECT_EQ(chain.sbo_target(3, 5), 4);   // 6
  EXPECT_EQ(chain.sbo_target(4, 5), -1);  // nothing left
  EXPECT_EQ(chain.sbo_target(0, 7), 3);   // 3, 7 (not above 7), 9
  EXPECT_EQ(chain.sbo_target(2, 8), -1);  // 2, 8: never above 8
}

// The sbo's laws as the builder and the validation run them, on hand-set law durations
// {3, 4, 2, 6} steps and a 5-step boot: booting throughout, the boot's remainder in the last law.
TEST(SimulationSetup, SboPhasesSplitTheBootOverTheLawsItSpans) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"waypoints", "[[1.6, 1.3], [2.2, 1.6], [2.6, 1.9], [4.0, 3.0]]"}}), "fixture.yaml");
  SimulationSetup setup(sc);
  ASSERT_EQ(setup.chain.laws.size(), 4u);
  const int steps[] = {3, 4, 2, 6};
  for (int k = 0; k < 4; ++k) setup.chain.laws[static_cast<std::size_t>(k)].delta_steps = steps[k];
  setup.boot_steps = 5;
  struct Expected {
    int i;
    std::vector<int> laws, fixed;
    int on_after;
  };
  // Hand-computed: the laws from i+1 until their durations exceed 5 steps; the last one is on
  // after 5 minus the steps booted before it.
  for (const Expected& e : {Expected{0, {1, 2}, {3}, 2}, Expected{1, {2, 3}, {4}, 1}, Expected{2, {3, 4}, {2}, 3},
                            Expected{3, {4}, {}, 5}}) {
    const std::vector<LawPhase> ph = setup.sbo_phases(e.i);
    ASSERT_EQ(ph.size(), e.laws.size()) << "i = " << e.i;
    for (std::size_t k = 0; k < ph.size(); ++k) {
      EXPECT_EQ(ph[k].law, e.laws[k]);
      EXPECT_TRUE(ph[k].booting);
      if (k + 1 < ph.size()) {
        EXPECT_EQ(ph[k].fixed_steps, e.fixed[k]);
        EXPECT_EQ(ph[k].on_after_steps, -1);  // localization is not on during this law
      }
    }
    EXPECT_EQ(ph.back().on_after_steps, e.on_after) << "i = " << e.i;
  }
  EXPECT_THROW(setup.sbo_phases(4), std::logic_error);  // no law left to finish booting in
  EXPECT_TRUE(setup.offers_sbo(1, 0));
  EXPECT_FALSE(setup.offers_sbo(1, 1));  // the diagonal offers `on` instead
  EXPECT_FALSE(setup.offers_sbo(4, 0));  // the end
}

class BuiltFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = load_scenario_text(scenario_yaml({{"abstraction", "{particles: 300, seed: 11}"}}), "fixture.yaml");
    mdp_ = build_mdp(sc_, quiet());
  }
  Scenario sc_;
  TriangularMdp mdp_;
};

TEST_F(BuiltFixture, FollowsTheActionAvailabilityRulesAndTheSizeFormula) {
  const int n = mdp_.waypoints();
  const SimulationSetup setup(sc_);
  int without_sbo = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j) {
      const MdpState& s = mdp_.state(mdp_.decision_state(i, j));
      EXPECT_LE(s.choices.size(), 2u);
      if (i == n) {
        ASSERT_EQ(s.choices.size(), 1u);
        EXPECT_EQ(s.choices[0].action, Action::end);
        continue;
      }
      EXPECT_NE(find_choice(s, Action::off), nullptr);
      EXPECT_EQ(find_choice(s, Action::on) != nullptr, i == j) << "on only at s_i^i";
      long long rest = 0;
      for (int k = i + 1; k <= n; ++k) rest += setup.chain.law(k).delta_steps;
      const bool sbo_offered = j < i && rest > setup.boot_steps;
      EXPECT_EQ(find_choice(s, Action::sbo) != nullptr, sbo_offered) << i << "," << j;
      if (j < i && !sbo_offered) ++without_sbo;
    }
  EXPECT_EQ(mdp_.choice_count(), static_cast<std::size_t>(n * n + 2 * n + 4 - without_sbo));
  EXPECT_EQ(mdp_.check(), "");
}

TEST_F(BuiltFixture, TransitionsGoWhereTheDesignSays) {
  const int n = mdp_.waypoints();
  const SimulationSetup setup(sc_);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      const MdpState& s = mdp_.state(mdp_.decision_state(i, j));
      for (const Choice& c : s.choices) {
        StateId expected = 0;
        if (c.action == Action::off) expected = mdp_.decision_state(i + 1, j);
        if (c.action == Action::on) expected = mdp_.decision_state(i + 1, i + 1);
        if (c.action == Action::sbo) {
          const int m = setup.chain.sbo_target(i, setup.boot_steps);
          expected = mdp_.decision_state(m, m);
        }
        for (const Transition& t : c.transitions)
          EXPECT_TRUE(t.target == expected || t.target == mdp_.coll()) << action_name(c.action);
      }
    }
}

TEST(MdpBuilder, IsIdenticalForAnyThreadCountAndRepeatedRuns) {
  const Scenario shared = load_scenario_text(
      scenario_yaml({{"abstraction", "{particles: 200, seed: 5, covariance: shared}"}}), "fixture.yaml");
  std::ostringstream shared1, shared2;
  write_mdp_json(build_mdp(shared, quiet(1)), shared1);
  write_mdp_json(build_mdp(shared, quiet(2)), shared2);
  EXPECT_EQ(shared1.str(), shared2.str());

  const Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{particles: 200, seed: 5}"}}), "fixture.yaml");
  auto text = [&](unsigned threads) {
    std::ostringstream out;
    write_mdp_json(build_mdp(sc, quiet(threads)), out);
    return out.str();
  };
  const std::string one = text(1);
  EXPECT_EQ(one, text(2));
  EXPECT_EQ(one, text(3));
  EXPECT_EQ(one, text(1));
  BuildOptions other = quiet(1);
  other.seed = 6;
  other.seed_set = true;
  std::ostringstream out;
  write_mdp_json(build_mdp(sc, other), out);
  EXPECT_NE(one, out.str()) << "a different seed must give different particles";
  EXPECT_NE(one, shared1.str()) << "the unicycle's gain depends on where its filter is linearized";
}

// linear2d: P does not depend on the state, so one shared covariance is exactly every
// particle's, and the setting changes nothing.
TEST(MdpBuilder, CovarianceSettingIsANoOpForTheLinearModel) {
  auto mdp_text = [](const std::string& covariance) {
    const Scenario sc = load_scenario_text(
        scenario_yaml({{"model", "linear2d"}, {"initial_state", "[1.0, 1.0]"},
                       {"controller", "{eps_mean_m: 0.05, eps_var: 1.0e-4, timeout_s: 60, reach_radius_m: 0.1}"},
                       {"abstraction", "{particles: 100, seed: 2, covariance: " + covariance + "}"}}),
        "fixture.yaml");
    std::ostringstream out;
    write_mdp_json(build_mdp(sc, quiet(1)), out);
    return out.str();
  };
  const std::string shared = mdp_text("shared"), own = mdp_text("per-particle");
  // Only the scenario hash (the file's bytes) may differ.
  auto without_hash = [](std::string s) {
    const auto at = s.find("\"scenario_hash\"");
    return at == std::string::npos ? s : s.substr(0, at) + s.substr(s.find('\n', at));
  };
  EXPECT_EQ(without_hash(shared), without_hash(own));
}

// Zero noise: the closed loop is deterministic, so every probability is 0 or 1 as the geometry
// dictates, and the localization-off chain costs exactly base power times sum of Delta t.
TEST(MdpBuilder, ZeroNoiseGivesCertainOutcomes) {
  Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{particles: 50, seed: 1}"}}), "fixture.yaml");
  sc.sigma_w = 0.0;
  sc.odometry.sigma = 0.0;
  sc.modules[0].sensor.sigma = 0.0;
  const TriangularMdp mdp = build_mdp(sc, quiet());
  const SimulationSetup setup(sc);
  const int n = mdp.waypoints();
  for (const MdpState& s : mdp.states())
    for (const Choice& c : s.choices)
      for (const Transition& t : c.transitions) EXPECT_EQ(t.count, mdp.particles());
  double off_energy = 0, sum_dt = 0;
  for (int i = 0; i < n; ++i) {
    const Choice* off = find_choice(mdp.state(mdp.decision_state(i, 0)), Action::off);
    ASSERT_NE(off, nullptr);
    EXPECT_EQ(count_to(*off, mdp.decision_state(i + 1, 0)), mdp.particles());
    off_energy += off->energy_j;
    EXPECT_EQ(off->energy_loc_j, 0.0);
    sum_dt += setup.chain.law(i + 1).delta_steps * sc.dt_s;
  }
  EXPECT_NEAR(off_energy, sc.base_power_w * sum_dt, 1e-9);
  EXPECT_EQ(count_to(mdp.state(mdp.decision_state(n, 0)).choices[0], mdp.targ()), mdp.particles());
}

// Without noise the on-law from B~_i ends exactly where the nominal chain's trigger fired, so
// the on-chain's beliefs are the nominal ones and the MDPs agree.
TEST(MdpBuilder, ZeroNoiseOnChainIsTheNominalChain) {
  auto build = [](const std::string& belief) {
    Scenario sc = load_scenario_text(
        scenario_yaml({{"abstraction", "{particles: 20, seed: 1, belief: " + belief + "}"}}), "fixture.yaml");
    sc.sigma_w = 0.0;
    sc.odometry.sigma = 0.0;
    sc.modules[0].sensor.sigma = 0.0;
    return build_mdp(sc, quiet());
  };
  const TriangularMdp nominal = build("nominal"), chain = build("on-chain");
  ASSERT_EQ(nominal.states().size(), chain.states().size());
  for (std::size_t k = 0; k < nominal.states().size(); ++k) {
    const MdpState &a = nominal.states()[k], &b = chain.states()[k];
    ASSERT_EQ(a.choices.size(), b.choices.size()) << "state " << k;
    for (std::size_t c = 0; c < a.choices.size(); ++c) {
      EXPECT_NEAR(a.choices[c].energy_j, b.choices[c].energy_j, 1e-9 * (1 + a.choices[c].energy_j)) << "state " << k;
      ASSERT_EQ(a.choices[c].transitions.size(), b.choices[c].transitions.size());
      for (std::size_t t = 0; t < a.choices[c].transitions.size(); ++t)
        EXPECT_EQ(a.choices[c].transitions[t].count, b.choices[c].transitions[t].count);
    }
  }
}

// With noise the on-chain's B~_{i+1} is where the on-law from B~_i leaves its particles: the `on`
// choice of s_i^i and every choice of diagonal 0 are the same simulation in both, the later
// diagonals start elsewhere; and the build is the same for any thread count.
TEST(MdpBuilder, OnChainChangesOnlyTheLaterDiagonalsAndIsThreadIndependent) {
  auto build = [](const std::string& belief, unsigned threads) {
    const Scenario sc = load_scenario_text(
        scenario_yaml({{"abstraction", "{particles: 300, seed: 4, belief: " + belief + "}"}}), "fixture.yaml");
    return build_mdp(sc, quiet(threads));
  };
  const TriangularMdp nominal = build("nominal", 1), chain = build("on-chain", 1);
  // With more than one thread the columns run beside the chain and wait for their B~_j.
  std::ostringstream one, two, three;
  write_mdp_json(chain, one);
  write_mdp_json(build("on-chain", 2), two);
  write_mdp_json(build("on-chain", 3), three);
  EXPECT_EQ(one.str(), two.str());
  EXPECT_EQ(one.str(), three.str());
  const int n = nominal.waypoints();
  bool later_differs = false;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j) {
      const MdpState &a = nominal.state(nominal.decision_state(i, j)), &b = chain.state(chain.decision_state(i, j));
      ASSERT_EQ(a.choices.size(), b.choices.size());
      for (std::size_t c = 0; c < a.choices.size(); ++c) {
        const bool same = a.choices[c].energy_j == b.choices[c].energy_j;
        if (j == 0) {
          EXPECT_TRUE(same) << "s_" << i << "^0 " << action_name(a.choices[c].action);
        } else if (!same) {
          later_differs = true;
        }
      }
    }
  EXPECT_TRUE(later_differs) << "the on-chain must start the diagonals j > 0 from other particles";
}

// While the module boots the robot drives as under `off`, so an sbo whose boot outlasts law
// i+1 continues the off-law's own particles: every particle the off-law loses the sbo loses too
// (with independent streams either could lose more), and it spends at least as long.
TEST(MdpBuilder, SboContinuesTheOffLawsParticlesThroughTheFirstBootingLaw) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"abstraction", "{particles: 400, seed: 2}"}, {"sigma_w", "0.15"},
                     {"waypoints", "[[1.6, 1.3], [2.2, 1.6], [2.6, 1.9], [3.1, 2.4], [3.6, 2.7], [4.0, 3.0]]"}}),
      "fixture.yaml");
  const SimulationSetup setup(sc);
  const TriangularMdp mdp = build_mdp(sc, quiet());
  int shared = 0, lossy = 0;
  for (int j = 0; j <= mdp.waypoints(); ++j)
    for (int i = j + 1; i < mdp.waypoints(); ++i) {
      const int m = setup.chain.sbo_target(i, setup.boot_steps);
      if (m <= i + 1) continue;
      const MdpState& st = mdp.state(mdp.decision_state(i, j));
      const Choice* off = find_choice(st, Action::off);
      const Choice* sbo = find_choice(st, Action::sbo);
      ASSERT_NE(off, nullptr);
      ASSERT_NE(sbo, nullptr);
      ++shared;
      const std::uint64_t off_lost = count_to(*off, mdp.coll()), sbo_lost = count_to(*sbo, mdp.coll());
      EXPECT_GE(sbo_lost, off_lost) << "s_" << i << "^" << j;
      EXPECT_GE(sbo->duration_s, off->duration_s) << "s_" << i << "^" << j;
      lossy += off_lost > 0 ? 1 : 0;
    }
  EXPECT_GT(shared, 0) << "the fixture must have an sbo that spans several laws";
  EXPECT_GT(lossy, 0) << "the fixture must lose particles in some off-law";
}

TEST(MdpBuilder, ZeroNoiseThroughAWallCollidesSurelyAndLaterStatesAreUnreachable) {
  // The straight segment from waypoint 1 to waypoint 2 crosses the wall at x in [2.9, 3.1].
  Scenario sc = load_scenario_text(
      scenario_yaml({{"obstacles", "[{polygon: [[2.9, 0.5], [3.1, 0.5], [3.1, 2.5], [2.9, 2.5]]}]"},
                     {"waypoints", "[[2.0, 1.5], [4.0, 1.5], [5.0, 1.5]]"},
                     {"target", "[[4.5, 1.0], [5.5, 1.0], [5.5, 2.0], [4.5, 2.0]]"},
                     {"initial_state", "[1.0, 1.5, 0.0, 0.0]"},
                     {"abstraction", "{particles: 20, seed: 1}"}}),
      "wall.yaml");
  sc.sigma_w = 0.0;
  sc.odometry.sigma = 0.0;
  sc.modules[0].sensor.sigma = 0.0;
  const TriangularMdp mdp = build_mdp(sc, quiet());
  const Choice* off = find_choice(mdp.state(mdp.decision_state(1, 0)), Action::off);
  ASSERT_NE(off, nullptr);
  EXPECT_EQ(count_to(*off, mdp.coll()), mdp.particles());
  EXPECT_GT(off->duration_s, 0.0);  // a collided robot consumed until it hit the wall
  const MdpState& dead = mdp.state(mdp.decision_state(2, 0));
  EXPECT_EQ(dead.reached, 0u);
  for (const Choice& c : dead.choices) {
    EXPECT_EQ(count_to(c, mdp.coll()), mdp.particles());
    EXPECT_EQ(c.energy_j, 0.0);
  }
}

// One integration step of a linear-Gaussian system whose waypoint is where it stands: the next
// position is x0 + sigma_w sqrt(dt) xi, so the probability of entering the half-plane
// x > x0 + d is 1 - Phi(d / (sigma_w sqrt(dt))).
TEST(MdpBuilder, HalfPlaneCollisionMatchesTheClosedForm) {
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
                     {"abstraction", "{particles: 40000, seed: 9}"}}),
      "halfplane.yaml");
  sc.sigma_w = sigma_w;
  const TriangularMdp mdp = build_mdp(sc, quiet(2));
  const Choice* off = find_choice(mdp.state(mdp.decision_state(0, 0)), Action::off);
  ASSERT_NE(off, nullptr);
  const double p_hat = static_cast<double>(count_to(*off, mdp.coll())) / mdp.particles();
  const double p = 0.5 * std::erfc(d / (sigma_w * std::sqrt(dt)) / std::sqrt(2.0));
  const double se = std::sqrt(p * (1 - p) / mdp.particles());
  EXPECT_NEAR(p_hat, p, 4 * se) << "closed form " << p;
  EXPECT_NEAR(off->duration_s, dt, 1e-12);  // one step, collided or not
}

// The colliding step is counted (docs/semantics.md): a robot starting at 1 m/s toward a wall
// 0.02 m ahead is inside it after its first Euler step (x1 = 1 + 1 m/s x dt = 1.03125 m, no
// noise), so every particle of either action at s_0^0 collides there, and each action costs
// exactly one step: dt = 0.03125 s, base 42 W x dt = 1.3125 J off, plus P_on 8 W x dt = 0.25 J on.
TEST(MdpBuilder, ACollidingStepIsCountedInDurationAndEnergy) {
  Scenario sc = load_scenario_text(wall_ahead_yaml(), "wall-ahead.yaml");
  sc.sigma_w = 0.0;
  sc.odometry.sigma = 0.0;
  sc.modules[0].sensor.sigma = 0.0;
  const TriangularMdp mdp = build_mdp(sc, quiet());
  const MdpState& start = mdp.state(mdp.decision_state(0, 0));
  const Choice* on = find_choice(start, Action::on);
  const Choice* off = find_choice(start, Action::off);
  ASSERT_NE(on, nullptr);
  ASSERT_NE(off, nullptr);
  EXPECT_EQ(count_to(*on, mdp.coll()), mdp.particles());
  EXPECT_EQ(count_to(*off, mdp.coll()), mdp.particles());
  EXPECT_EQ(on->duration_s, 0.03125);
  EXPECT_EQ(on->energy_loc_j, 0.25);
  EXPECT_EQ(on->energy_j, 1.5625);
  EXPECT_EQ(off->duration_s, 0.03125);
  EXPECT_EQ(off->energy_loc_j, 0.0);
  EXPECT_EQ(off->energy_j, 1.3125);
}

TEST(MdpBuilder, RefusesParticleCountsAboveTheMemoryCap) {
  const Scenario sc = load_scenario_text(scenario_yaml(), "fixture.yaml");
  BuildOptions o = quiet();
  o.particles = 1000000000;
  o.max_memory_bytes = std::size_t{1} << 30;
  try {
    build_mdp(sc, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos);
    // The count came from the options (--particles), not from the scenario file.
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.field(), "--particles");
    EXPECT_NE(e.problem().find("mostly for 1000000000 particles per belief x 1 threads"), std::string::npos) << e.what();
  }
  o.particles = 0;
  BuildOptions from_file = o;
  Scenario many = sc;
  many.particles = 1000000000;
  try {
    check_build_memory(many, from_file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "fixture.yaml");
    EXPECT_EQ(e.field(), "abstraction.particles");
  }
}

// The triangle's states grow as the waypoints squared: at 10 particles a long route is refused
// for its waypoints, by the parts' own figures (2000 bytes a state, hand-computed below).
TEST(MdpBuilder, BlamesTheWaypointsWhenTheyDriveTheMemory) {
  Scenario sc = load_scenario_text(scenario_yaml(), "fixture.yaml");
  const Point2 last = sc.waypoints.back();
  sc.waypoints.assign(1999, sc.waypoints.front());
  sc.waypoints.push_back(last);
  sc.particles = 10;
  const auto parts = build_memory_parts(sc, 10, 2, false);
  ASSERT_GE(parts.size(), 2u);
  EXPECT_EQ(parts[1].bytes, std::size_t{2001} * 2002 / 2 * 2000 + 3 * 2000);  // 2,003,004 states
  EXPECT_EQ(parts[1].field, "trajectory.waypoints");
  EXPECT_LT(parts[0].bytes, std::size_t{1} << 20);  // 10 particles x 2 threads: under a MiB
  BuildOptions o = quiet();
  o.threads = 2;
  o.max_memory_bytes = std::size_t{512} << 20;
  try {
    check_build_memory(sc, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory.waypoints") << e.what();
    EXPECT_NE(e.problem().find("mostly for the 2003004 states of 2000 waypoints"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("expected fewer waypoints"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tradeoff
