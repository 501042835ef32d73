// Hand-computed Pareto fronts of small MDPs: 2, 3 and 4 objectives, and the degenerate cases
// (one point, all schedules equal, a segment, ties, coplanar vertices).
#include "solver/pareto_front.h"

#include <gtest/gtest.h>

#include <array>

#include "solver/front_membership.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

using test::GeneralMdpBuilder;

const std::vector<Objective> kTargEnergy = {Objective::p_targ, Objective::e_energy};
const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

// One decision state whose choices go to targ with probability p (else free) at energy e.
TriangularMdp one_step(const std::vector<std::pair<double, double>>& p_targ_energy) {
  GeneralMdpBuilder b;
  b.add_state();
  const StateId coll = b.add_absorbing(StateKind::coll);
  const StateId targ = b.add_absorbing(StateKind::targ);
  const StateId free = b.add_absorbing(StateKind::free);
  (void)coll;
  for (auto [p, e] : p_targ_energy) {
    std::vector<std::pair<StateId, double>> t;
    if (p > 0) t.push_back({targ, p});
    if (p < 1) t.push_back({free, 1 - p});
    b.add_choice(0, Action::off, t, e);
  }
  return b.build(0);
}

void expect_vertices(const ParetoFront& f, const std::vector<std::vector<double>>& expected) {
  ASSERT_EQ(f.vertices.size(), expected.size());
  for (std::size_t v = 0; v < expected.size(); ++v)
    for (std::size_t k = 0; k < f.objectives.size(); ++k)
      EXPECT_NEAR(f.vertices[v].values.get(f.objectives[k]), expected[v][k], 1e-12)
          << "vertex " << v << " objective " << objective_name(f.objectives[k]);
}

TEST(ParetoFront, TwoObjectivesKeepsExactlyTheConvexVertices) {
  // (0.6, 2.5) lies above the segment (0.5, 1)-(0.9, 3); (0.5, 1.2) is dominated by (0.5, 1).
  const auto mdp = one_step({{0.5, 1.0}, {0.9, 3.0}, {0.6, 2.5}, {0.95, 10.0}, {0.5, 1.2}});
  const ParetoFront f = compute_pareto_front(mdp, kTargEnergy);
  expect_vertices(f, {{0.95, 10.0}, {0.9, 3.0}, {0.5, 1.0}});
  EXPECT_TRUE(f.stats.complete);
  EXPECT_EQ(f.affine_dimension, 2);
}

TEST(ParetoFront, TinyPrismModelHasTheFourKnownVertices) {
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kThree);
  // (energy, P_targ, P_coll) = (1.9, 0.855, 0.145), (2.35, 0.891, 0.1), (3.5, 0.8, 0), (5, 0.98, 0.02),
  // listed best P_targ first.
  expect_vertices(f, {{0.98, 0.02, 5.0}, {0.891, 0.1, 2.35}, {0.855, 0.145, 1.9}, {0.8, 0.0, 3.5}});
  EXPECT_EQ(f.affine_dimension, 3);
  // Each vertex's schedule evaluates to it.
  for (const ParetoVertex& v : f.vertices) {
    const ObjectiveValues e = test::evaluate_choices(test::tiny_nm_mdp(), v.choice);
    EXPECT_NEAR(e.energy_j, v.values.energy_j, 1e-12);
    EXPECT_NEAR(e.p_targ, v.values.p_targ, 1e-12);
  }
}

TEST(ParetoFront, TinyPrismModelTwoObjectivesDropsTheDominatedSchedule) {
  // (3.5, 0.8) is dominated by (1.9, 0.855); the other three are convex in (P_targ, energy).
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kTargEnergy);
  expect_vertices(f, {{0.98, 5.0}, {0.891, 2.35}, {0.855, 1.9}});
}

TEST(ParetoFront, FourObjectivesOnTinyModel) {
  // Durations ("time" rewards): fast+dash 1.9, fast+careful 3.7, safe+wait 6, safe+push 3.
  const std::vector<Objective> four = {Objective::p_targ, Objective::p_coll, Objective::e_energy,
                                       Objective::e_duration};
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), four);
  expect_vertices(f, {{0.98, 0.02, 5.0, 3.0}, {0.891, 0.1, 2.35, 3.7}, {0.855, 0.145, 1.9, 1.9},
                      {0.8, 0.0, 3.5, 6.0}});
}

TEST(ParetoFront, SingleScheduleGivesOnePoint) {
  const auto mdp = one_step({{0.7, 4.0}});
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  expect_vertices(f, {{0.7, 0.0, 4.0}});
  EXPECT_EQ(f.affine_dimension, 0);
}

TEST(ParetoFront, AllSchedulesEqualGiveOnePoint) {
  const auto mdp = one_step({{0.7, 4.0}, {0.7, 4.0}, {0.7, 4.0}});
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  expect_vertices(f, {{0.7, 0.0, 4.0}});
}

TEST(ParetoFront, ZeroProbabilityTargetAndConstantObjectives) {
  // P_targ = 0 and P_coll = 0 for every schedule: the front is the cheapest schedule.
  const auto mdp = one_step({{0.0, 4.0}, {0.0, 2.0}});
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  expect_vertices(f, {{0.0, 0.0, 2.0}});
}

TEST(ParetoFront, SegmentInThreeObjectives) {
  // P_coll is 0 for every schedule, so the 3-objective front is a segment.
  const auto mdp = one_step({{0.5, 1.0}, {0.9, 3.0}, {0.6, 2.5}});
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  expect_vertices(f, {{0.9, 0.0, 3.0}, {0.5, 0.0, 1.0}});
  EXPECT_EQ(f.affine_dimension, 1);
}

TEST(ParetoFront, TiedSchedulesAreReportedOnce) {
  // s0 has two identical choices to s1; s1 trades P_targ against energy.
  GeneralMdpBuilder b;
  b.add_state();
  b.add_state();
  b.add_absorbing(StateKind::coll);
  const StateId targ = b.add_absorbing(StateKind::targ);
  const StateId free = b.add_absorbing(StateKind::free);
  b.add_choice(0, Action::on, {{1, 1.0}}, 1.0);
  b.add_choice(0, Action::off, {{1, 1.0}}, 1.0);
  b.add_choice(1, Action::on, {{targ, 0.9}, {free, 0.1}}, 3.0);
  b.add_choice(1, Action::off, {{targ, 0.5}, {free, 0.5}}, 1.0);
  const ParetoFront f = compute_pareto_front(b.build(), kThree);
  expect_vertices(f, {{0.9, 0.0, 4.0}, {0.5, 0.0, 2.0}});
}

TEST(ParetoFront, CoplanarVerticesOfAProductMdp) {
  // Independent choices in s0 and s1 add up: the four schedules form a planar parallelogram,
  // every corner optimal for some positive weights. Costs (P_coll, E, D):
  // s0: u = (0, 0, 2) | v = (0, 2, 0); s1: p = (0.2, 0, 0) | q = (0, 1, 1).
  GeneralMdpBuilder b;
  b.add_state();
  b.add_state();
  const StateId coll = b.add_absorbing(StateKind::coll);
  b.add_absorbing(StateKind::targ);
  const StateId free = b.add_absorbing(StateKind::free);
  b.add_choice(0, Action::on, {{1, 1.0}}, 0.0, 0.0, 2.0);
  b.add_choice(0, Action::off, {{1, 1.0}}, 2.0, 0.0, 0.0);
  b.add_choice(1, Action::on, {{coll, 0.2}, {free, 0.8}}, 0.0, 0.0, 0.0);
  b.add_choice(1, Action::off, {{free, 1.0}}, 1.0, 0.0, 1.0);
  const std::vector<Objective> obj = {Objective::p_coll, Objective::e_energy, Objective::e_duration};
  const ParetoFront f = compute_pareto_front(b.build(), obj);
  expect_vertices(f, {{0.0, 1.0, 3.0}, {0.0, 3.0, 1.0}, {0.2, 0.0, 2.0}, {0.2, 2.0, 0.0}});
  EXPECT_EQ(f.affine_dimension, 2);
}

TEST(ParetoFront, MembershipOfKnownPoints) {
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kThree);
  ObjectiveValues mid;  // midpoint of two vertices: on the front, not a vertex
  mid.p_targ = 0.5 * (0.98 + 0.891);
  mid.p_coll = 0.5 * (0.02 + 0.1);
  mid.energy_j = 0.5 * (5.0 + 2.35);
  EXPECT_TRUE(is_pareto_optimal(f, mid));
  EXPECT_EQ(vertex_index(f, mid), -1);
  ObjectiveValues worse = mid;
  worse.energy_j += 0.1;
  EXPECT_FALSE(is_pareto_optimal(f, worse));
  EXPECT_TRUE(is_weakly_dominated_by_front(f, worse));
  ObjectiveValues better = mid;
  better.energy_j -= 0.1;
  EXPECT_FALSE(is_weakly_dominated_by_front(f, better));
  EXPECT_EQ(vertex_index(f, f.vertices[2].values), 2);
}

TEST(ParetoFront, RejectsBadObjectiveLists) {
  const auto mdp = one_step({{0.5, 1.0}});
  EXPECT_THROW(compute_pareto_front(mdp, {Objective::p_targ}), std::invalid_argument);
  EXPECT_THROW(compute_pareto_front(mdp, {Objective::p_targ, Objective::p_targ}), std::invalid_argument);
}

}  // namespace
}  // namespace tradeoff
