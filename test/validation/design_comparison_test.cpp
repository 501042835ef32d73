// Design comparison on two synthetic MDPs: the same MDP against itself is "equal" everywhere,
// and a copy whose every energy is higher is dominated by the original at every bound.
#include "validation/design_comparison.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"

namespace tradeoff {
namespace {

FrontFile front_of(const TriangularMdp& mdp, const std::string& name) {
  const std::vector<Objective> objs = {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration};
  const ParetoFront f = compute_pareto_front(mdp, objs);
  FrontFile ff;
  ff.scenario_name = name;
  ff.objectives = objs;
  for (const ParetoVertex& v : f.vertices) ff.vertices.push_back(v.values);
  return ff;
}

TriangularMdp sample(double extra_energy_j) {
  RandomTriangularOptions o;
  o.waypoints = 6;
  o.seed = 4;
  TriangularMdp m = random_triangular_mdp(o);
  for (StateId s = 0; s < m.state_count(); ++s)
    for (Choice& c : m.state(s).choices)
      if (c.energy_j > 0) c.energy_j += extra_energy_j;
  return m;
}

TEST(DurationBounds, ParseLessOrEqualAndEquality) {
  const auto b = parse_duration_bounds("<=130,120,=90", "--durations");
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].duration_s, 130.0);
  EXPECT_FALSE(b[0].equality);
  EXPECT_FALSE(b[1].equality);
  EXPECT_TRUE(b[2].equality);
  EXPECT_EQ(b[2].text(), "E_duration = 90 s");
  EXPECT_THROW(parse_duration_bounds("<=abc", "--durations"), InputError);
}

TEST(CompareDesigns, ADesignAgainstItselfIsEqualAndItsFrontsDominateEachOther) {
  const TriangularMdp m = sample(0.0);
  const FrontFile f = front_of(m, "a");
  ObjectiveValues mid = f.vertices.front();
  const double d = mid.duration_s * 1.01;
  const Comparison c = compare_designs(m, f, m, f, {{d, false}});
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0].verdict, "equal");
  EXPECT_EQ(c.a_dominated_by_b, c.a_vertices);
  EXPECT_EQ(c.b_dominated_by_a, c.b_vertices);
}

TEST(CompareDesigns, HigherEnergyEverywhereIsDominated) {
  const TriangularMdp a = sample(0.0), b = sample(5.0);
  const FrontFile fa = front_of(a, "a"), fb = front_of(b, "b");
  double longest = 0;
  for (const ObjectiveValues& v : fa.vertices) longest = std::max(longest, v.duration_s);
  const Comparison c = compare_designs(a, fa, b, fb, {{longest + 1.0, false}});
  EXPECT_EQ(c.rows[0].verdict, "A dominates");
  EXPECT_LT(c.rows[0].a.energy_j, c.rows[0].b.energy_j);
  EXPECT_EQ(c.b_dominated_by_a, c.b_vertices);
  EXPECT_LT(c.a_dominated_by_b, c.a_vertices);
  const Comparison tight = compare_designs(a, fa, b, fb, {{1e-3, false}});
  EXPECT_EQ(tight.rows[0].verdict, "neither feasible");
}

}  // namespace
}  // namespace tradeoff
