// The interval MDP and its robust values: closed forms of the Clopper-Pearson bounds at a zero and
// a full count, the union bound's statement count, and the robust value of every schedule against
// brute force over the intervals' extreme points and over all deterministic schedules.
#include "solver/robust_values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "../abstraction/scenario_fixtures.h"
#include "common/input_error.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/robust_choice.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

TriangularMdp one_waypoint() { return test::one_waypoint_counted_mdp(); }

TEST(IntervalMdp, ClopperPearsonAtZeroAndFullCountsHasItsClosedForm) {
  const TriangularMdp mdp = one_waypoint();
  const IntervalMdp imdp(mdp, 0.05);
  // Statements: on, off, end at s_1^0, end at s_1^1 (two outcomes each, one unseen at s_1^1),
  // and the rewards with a range: on 3, off 2 (energy_loc's range is 0).
  EXPECT_EQ(imdp.statements(), 4u + 3u + 2u);
  const double alpha = 0.05 / 9;
  const IntervalChoice& end11 = imdp.choice(mdp.decision_state(1, 1), 0);
  ASSERT_EQ(end11.transitions.size(), 2u);
  // 100 of 100: the lower bound is (alpha/2)^(1/N); the unseen free outcome gets 1 minus it.
  EXPECT_EQ(end11.transitions[0].target, mdp.targ());
  EXPECT_NEAR(end11.transitions[0].low, std::pow(alpha / 2, 1.0 / 100), 1e-12);
  EXPECT_DOUBLE_EQ(end11.transitions[0].high, 1.0);
  EXPECT_EQ(end11.transitions[1].target, mdp.free());
  EXPECT_NEAR(end11.transitions[1].high, 1 - std::pow(alpha / 2, 1.0 / 100), 1e-12);
  // The intervals contain the estimates, and the energy bound lies above the mean, below its range.
  const IntervalChoice& off = imdp.choice(mdp.decision_state(0, 0), 1);
  EXPECT_LT(off.transitions[0].low, 0.8);
  EXPECT_GT(off.transitions[0].high, 0.8);
  EXPECT_GT(off.reward_high[0], 8.8);
  EXPECT_LE(off.reward_high[0], 20.0);
  EXPECT_EQ(off.reward_high[1], 0.0);
}

TEST(IntervalMdp, VersionOneMdpIsRefused) {
  TriangularMdp mdp = one_waypoint();
  mdp.state(0).choices[0].spread.reset();
  EXPECT_THROW(IntervalMdp(mdp, 0.05), InputError);
}

// The MDP with nature's choice fixed: each two-outcome choice at its first outcome's low or high
// end (`corner` bit), rewards at their upper bounds.
TriangularMdp corner_mdp(const TriangularMdp& mdp, const IntervalMdp& imdp, std::uint64_t corner,
                         std::vector<std::pair<StateId, std::size_t>>& two) {
  TriangularMdp m = mdp;
  for (StateId s = 0; s < m.state_count(); ++s) {
    MdpState& st = m.state(s);
    if (st.kind != StateKind::decision) continue;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const IntervalChoice& ic = imdp.choice(s, k);
      Choice& c = st.choices[k];
      c.transitions.clear();
      if (ic.transitions.size() == 2) {
        const std::size_t bit = two.size();
        two.emplace_back(s, k);
        const double p = (corner >> bit) & 1 ? ic.transitions[0].high : ic.transitions[0].low;
        c.transitions.push_back({ic.transitions[0].target, 0, p});
        c.transitions.push_back({ic.transitions[1].target, 0, 1 - p});
      } else {
        for (const IntervalTransition& t : ic.transitions) c.transitions.push_back({t.target, 0, t.high});
      }
      c.energy_j = ic.reward_high[0];
      c.energy_loc_j = ic.reward_high[1];
      c.duration_s = ic.reward_high[2];
    }
  }
  return m;
}

void check_against_corners(const TriangularMdp& mdp) {
  const IntervalMdp imdp(mdp, 0.05);
  std::vector<std::pair<StateId, std::size_t>> two;
  corner_mdp(mdp, imdp, 0, two);
  ASSERT_LE(two.size(), 16u) << "too many corners to enumerate";
  ASSERT_GE(two.size(), 4u) << "the fixture should leave nature several choices";
  const std::uint64_t corners = std::uint64_t{1} << two.size();
  std::vector<double> best_robust(5, 0.0);
  bool first_schedule = true;
  test::for_each_deterministic(mdp, [&](const std::vector<std::uint8_t>& c) {
    const Policy pol = Policy::deterministic(mdp, c);
    const ObjectiveValues robust = robust_bounds(imdp, pol);
    ObjectiveValues worst;
    for (std::uint64_t k = 0; k < corners; ++k) {
      std::vector<std::pair<StateId, std::size_t>> t;
      const ObjectiveValues v = evaluate_policy(corner_mdp(mdp, imdp, k, t), pol);
      for (Objective o : all_objectives()) {
        const double w = k == 0 ? v.get(o) : (is_maximized(o) ? std::min(worst.get(o), v.get(o))
                                                               : std::max(worst.get(o), v.get(o)));
        worst.set(o, w);
      }
    }
    for (Objective o : all_objectives()) {
      EXPECT_NEAR(robust.get(o), worst.get(o), 1e-12 * (1 + std::abs(worst.get(o)))) << objective_name(o);
      const std::size_t oi = static_cast<std::size_t>(o);
      if (first_schedule || (is_maximized(o) ? robust.get(o) > best_robust[oi] : robust.get(o) < best_robust[oi]))
        best_robust[oi] = robust.get(o);
    }
    first_schedule = false;
  });
  for (Objective o : all_objectives()) {
    const RobustOptimum opt = robust_optimum(imdp, o);
    EXPECT_NEAR(opt.value, best_robust[static_cast<std::size_t>(o)], 1e-12 * (1 + std::abs(opt.value)))
        << objective_name(o);
    EXPECT_NEAR(robust_bounds(imdp, Policy::deterministic(mdp, opt.choice)).get(o), opt.value,
                1e-12 * (1 + std::abs(opt.value)));
  }
}

TEST(IntervalMdp, RobustValuesEqualTheWorstCornerAndTheBestScheduleByBruteForce) {
  check_against_corners(one_waypoint());
}

TEST(IntervalMdp, RobustValuesOnAnAbstractedTwoWaypointMdpAgreeWithBruteForce) {
  // Two waypoints past a wall, few particles: collisions and unseen outcomes both occur.
  const Scenario sc = load_scenario_text(
      testing::scenario_yaml({{"dt", "0.0625"},
                              {"sigma_w", "0.03"},
                              {"odometry", "{sigma: 0.5, rate_hz: 8}"},
                              {"localization", "{sigma: 0.03, rate_hz: 8}"},
                              {"controller", "{eps_mean_m: 0.05, eps_var: 1.0e-3, timeout_s: 60, reach_radius_m: 0.1}"},
                              {"obstacles", "[{name: low, polygon: [[1.6, 1.18], [3.4, 2.08], [3.4, 0.2], [1.6, 0.2]]}]"},
                              {"target", "[[2.6, 1.6], [3.4, 1.6], [3.4, 2.4], [2.6, 2.4]]"},
                              {"initial_state", "[1.0, 1.0, 0.0, 0.46]"},
                              {"waypoints", "[[2.0, 1.5], [3.0, 2.0]]"},
                              {"module", "{boot_time_s: 0.5, boot_energy_j: 20.0, on_power_w: 8.0}"},
                              {"abstraction", "{particles: 60, seed: 4}"}}),
      "two.yaml");
  BuildOptions o;
  o.show_progress = false;
  const TriangularMdp mdp = build_mdp(sc, o);
  check_against_corners(mdp);
}

TEST(RobustChoice, MeetsTheConstraintsByItsBoundsAndBeatsEveryVertexThatDoes) {
  const TriangularMdp mdp = one_waypoint();
  const IntervalMdp imdp(mdp, 0.05);
  const ParetoFront front = compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy});
  ASSERT_GE(front.vertices.size(), 2u);
  // A P_targ floor between the vertices' guarantees, so that some vertex meets it and some not.
  double lo = 1, hi = 0;
  for (const ParetoVertex& v : front.vertices) {
    const double b = robust_bounds(imdp, Policy::deterministic(mdp, v.choice)).p_targ;
    lo = std::min(lo, b);
    hi = std::max(hi, b);
  }
  ASSERT_LT(lo, hi);
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, (lo + hi) / 2}};
  const RobustChoice rc = robust_choice(mdp, imdp, front, q);
  ASSERT_TRUE(rc.feasible);
  const ObjectiveValues b = robust_bounds(imdp, rc.policy);
  EXPECT_GE(b.p_targ, (lo + hi) / 2);
  EXPECT_DOUBLE_EQ(b.energy_j, rc.bound.energy_j);
  for (const ParetoVertex& v : front.vertices) {
    const ObjectiveValues vb = robust_bounds(imdp, Policy::deterministic(mdp, v.choice));
    if (vb.p_targ >= (lo + hi) / 2) {
      EXPECT_LE(rc.bound.energy_j, vb.energy_j);
    }
  }
  // Beyond every guarantee: infeasible, with the robust optima as the best reachable.
  q.constraints = {{Objective::p_targ, Relation::at_least, robust_optimum(imdp, Objective::p_targ).value + 1e-6}};
  const RobustChoice none = robust_choice(mdp, imdp, front, q);
  EXPECT_FALSE(none.feasible);
  EXPECT_DOUBLE_EQ(none.best_reachable.p_targ, robust_optimum(imdp, Objective::p_targ).value);
  EXPECT_DOUBLE_EQ(none.best_reachable.energy_j, robust_optimum(imdp, Objective::e_energy).value);
}

TEST(RobustChoice, InfeasibleNamesTheNearestCandidateAndTheParticlesItWouldNeed) {
  const TriangularMdp mdp = one_waypoint();
  const IntervalMdp imdp(mdp, 0.05);
  const ParetoFront front = compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy});
  // Vertex 1 is `on`: P_targ 0.9 estimated (90 of 100 particles, then all in the target); its
  // guarantee g lies below. A floor halfway between them: met by the estimate, not by the
  // guarantee, and every other candidate's estimate is lower (nearer the floor or below it).
  ASSERT_NEAR(front.vertices[0].values.p_targ, 0.9, 1e-12);
  const double g = robust_bounds(imdp, Policy::deterministic(mdp, front.vertices[0].choice)).p_targ;
  ASSERT_LT(g, 0.9);
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, (g + 0.9) / 2}};
  const RobustChoice rc = robust_choice(mdp, imdp, front, q);
  ASSERT_FALSE(rc.feasible);
  EXPECT_EQ(rc.nearest_description, "vertex 1");
  ASSERT_EQ(rc.nearest_misses.size(), 1u);
  EXPECT_DOUBLE_EQ(rc.nearest_misses[0].guarantee, g);
  EXPECT_NEAR(rc.nearest_misses[0].estimate, 0.9, 1e-12);
  EXPECT_NEAR(rc.nearest_misses[0].miss, (0.9 - g) / 2, 1e-12);
  // The width 0.9 - g must shrink to the margin (0.9 - g) / 2: N x 2^2 = 400 particles.
  EXPECT_NEAR(rc.particles_needed, 400.0, 1e-6);
  // A floor above every estimate: no particle count helps; the nearest misses least.
  q.constraints = {{Objective::p_targ, Relation::at_least, 0.95}};
  const RobustChoice none = robust_choice(mdp, imdp, front, q);
  ASSERT_FALSE(none.feasible);
  EXPECT_TRUE(std::isinf(none.particles_needed));
  EXPECT_EQ(none.nearest_description, "vertex 1");
  EXPECT_NEAR(none.nearest_misses[0].miss, 0.95 - g, 1e-12);
}

TEST(RobustChoice, ParticlesToMeetFollowsTheSquareRootRule) {
  const Constraint targ{Objective::p_targ, Relation::at_least, 0.95};
  // Width 0.023, margin 0.011: 2000 x (0.023 / 0.011)^2.
  EXPECT_NEAR(particles_to_meet(2000, 0.961, 0.938, targ), 2000 * (0.023 / 0.011) * (0.023 / 0.011), 1e-6);
  // Already met: fewer than now.
  EXPECT_NEAR(particles_to_meet(2000, 0.961, 0.955, targ), 2000 * (0.006 / 0.011) * (0.006 / 0.011), 1e-6);
  // The estimate itself misses: never.
  EXPECT_TRUE(std::isinf(particles_to_meet(2000, 0.94, 0.92, targ)));
  const Constraint energy{Objective::e_energy, Relation::at_most, 100.0};
  EXPECT_NEAR(particles_to_meet(1000, 90.0, 110.0, energy), 1000 * 4.0, 1e-9);
  EXPECT_TRUE(std::isinf(particles_to_meet(1000, 100.0, 101.0, energy)));
}

}  // namespace
}  // namespace tradeoff
