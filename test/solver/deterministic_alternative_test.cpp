// The nearest deterministic vertex beside a randomized query answer, on the tiny PRISM model whose
// four vertices are known (P_targ, P_coll, E_energy): 1 (0.98, 0.02, 5), 2 (0.891, 0.1, 2.35),
// 3 (0.855, 0.145, 1.9), 4 (0.8, 0, 3.5); each expected vertex is picked by hand from those.
#include "solver/deterministic_alternative.h"

#include <gtest/gtest.h>

#include "solver/pareto_front.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

Query query(const std::string& constraints, std::optional<Objective> optimize, bool maximize = false) {
  Query q;
  q.optimize = optimize;
  q.maximize = maximize;
  q.constraints = parse_constraints(constraints, "test", "constraints");
  return q;
}

TEST(DeterministicAlternative, TheFrontIsTheKnownOne) {
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kThree);
  ASSERT_EQ(f.vertices.size(), 4u);
  EXPECT_NEAR(f.vertices[0].values.energy_j, 5.0, 1e-12);
  EXPECT_NEAR(f.vertices[1].values.energy_j, 2.35, 1e-12);
  EXPECT_NEAR(f.vertices[2].values.energy_j, 1.9, 1e-12);
  EXPECT_NEAR(f.vertices[3].values.energy_j, 3.5, 1e-12);
}

TEST(DeterministicAlternative, CheapestVertexMeetingTheConstraints) {
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kThree);
  // The LP's answer mixes (3.5077 J); of the vertices only 1 has P_targ >= 0.9 and P_coll <= 0.05.
  auto a = nearest_deterministic_vertex(f, query("P_targ>=0.9,P_coll<=0.05", Objective::e_energy));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->vertex, 1u);
  EXPECT_TRUE(a->meets_constraints);
  // P_targ >= 0.85: vertices 1, 2, 3 meet it; 3 is the cheapest (1.9 J).
  a = nearest_deterministic_vertex(f, query("P_targ>=0.85", Objective::e_energy));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->vertex, 3u);
  // Maximizing P_targ under E_energy <= 3.6: vertices 2, 3, 4 meet it; 2 has the most (0.891).
  a = nearest_deterministic_vertex(f, query("E_energy<=3.6", Objective::p_targ, true));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->vertex, 2u);
  // A constraint met exactly (up to rounding) counts as met: vertex 3's P_targ is 0.855.
  a = nearest_deterministic_vertex(f, query("P_targ>=0.855,E_energy<=2", Objective::p_coll));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->vertex, 3u);
  EXPECT_TRUE(a->meets_constraints);
}

TEST(DeterministicAlternative, NoVertexMeetsThemThenTheSmallestShortfall) {
  const ParetoFront f = compute_pareto_front(test::tiny_nm_mdp(), kThree);
  // P_targ >= 0.9 and E_energy <= 4: a mixture of 1 and 2 meets both, no vertex does. Shortfalls
  // in units of the vertices' ranges (P_targ 0.18, E_energy 3.1): 1 misses E by 1 / 3.1, 2 misses
  // P_targ by 0.009 / 0.18 = 0.05, 3 by 0.045 / 0.18, 4 by 0.1 / 0.18: vertex 2.
  const auto a = nearest_deterministic_vertex(f, query("P_targ>=0.9,E_energy<=4", Objective::p_coll));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->vertex, 2u);
  EXPECT_FALSE(a->meets_constraints);
  EXPECT_NEAR(a->shortfall, 0.05, 1e-9);
}

}  // namespace
}  // namespace tradeoff
