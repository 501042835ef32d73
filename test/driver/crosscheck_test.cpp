// compare_fronts / compare_query on hand-made inputs: the tiny fixture model's exact vertices
// against the PRISM-games vertices parsed from its real logs (exact with -paretoepsilon 0,
// shifted by 0.01 with the default epsilon), plus synthetic extra and missing vertices.
#include "driver/crosscheck.h"

#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "driver/prism_results.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kObjectives = {Objective::e_energy, Objective::p_targ,
                                            Objective::p_coll};

ParetoFront exact_tiny_front() {
  ParetoFront f;
  f.objectives = kObjectives;
  for (auto [e, t, c] : std::vector<std::tuple<double, double, double>>{
           {1.9, 0.855, 0.145}, {2.35, 0.891, 0.1}, {3.5, 0.8, 0.0}, {5.0, 0.98, 0.02}}) {
    ParetoVertex v;
    v.values.energy_j = e;
    v.values.p_targ = t;
    v.values.p_coll = c;
    f.vertices.push_back(v);
  }
  return f;
}

PrismParetoResult games_from(const std::string& log) {
  auto path = test::games_fixture(log);
  GamesParetoSet set = parse_games_pareto_set(test::slurp(path), path);
  PrismParetoResult r;
  r.objectives = kObjectives;
  for (const auto& v : set.vertices) {
    ObjectiveValues values;
    for (std::size_t k = 0; k < 3; ++k) values.set(kObjectives[k], v[k]);
    r.vertices.push_back(values);
  }
  return r;
}

TEST(Crosscheck, ExactGamesVerticesAgree) {
  ParetoComparison cmp = compare_fronts(exact_tiny_front(), games_from("outg_p1_pareto_eps0.log"));
  EXPECT_TRUE(cmp.agree);
  ASSERT_EQ(cmp.rows.size(), 4u);
  for (const auto& row : cmp.rows) {
    EXPECT_TRUE(row.within);
    EXPECT_GE(row.prism, 0);
    for (double d : row.difference) EXPECT_LE(std::abs(d), 5e-5);
  }
}

TEST(Crosscheck, DefaultEpsilonShiftIsADifference) {
  ParetoComparison cmp = compare_fronts(exact_tiny_front(), games_from("outg_p1_pareto.log"));
  EXPECT_FALSE(cmp.agree);
  // Each embedded vertex still finds its shifted twin as the nearest: differences of 0.01.
  for (const auto& row : cmp.rows) {
    ASSERT_EQ(row.difference.size(), 3u);
    EXPECT_NEAR(row.difference[0], 0.01, 1e-9);
    EXPECT_NEAR(row.difference[1], -0.01, 1e-9);
  }
}

TEST(Crosscheck, ExtraAndMissingVertices) {
  PrismParetoResult games = games_from("outg_p1_pareto_eps0.log");
  ObjectiveValues extra;
  extra.energy_j = 10;
  extra.p_targ = 0.99;
  games.vertices.push_back(extra);
  ParetoComparison cmp = compare_fronts(exact_tiny_front(), games);
  EXPECT_FALSE(cmp.agree);
  ASSERT_EQ(cmp.rows.size(), 5u);
  EXPECT_EQ(cmp.rows.back().embedded, -1);
  EXPECT_EQ(cmp.rows.back().prism, 4);

  games.vertices.erase(games.vertices.begin());  // the (5.0, 0.98, 0.02) vertex
  games.vertices.pop_back();
  EXPECT_FALSE(compare_fronts(exact_tiny_front(), games).agree);
}

TEST(Crosscheck, ToleranceHasAnAbsoluteAndARelativeTerm) {
  EXPECT_TRUE(kGamesVertexTolerance.accepts(0.85505, 0.855));
  EXPECT_FALSE(kGamesVertexTolerance.accepts(0.8551, 0.855));
  // 1e-5 relative: 0.01 J at 1000 J.
  EXPECT_TRUE(kGamesVertexTolerance.accepts(1000.0099, 1000.0));
  EXPECT_FALSE(kGamesVertexTolerance.accepts(1000.011, 1000.0));
  EXPECT_EQ(kGamesVertexTolerance.text(), "5e-05 + 1e-05 |value|");
  EXPECT_TRUE(Tolerance{}.accepts(std::nan(""), std::nan("")));
}

TEST(Crosscheck, QueryComparison) {
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, 0.9}};
  QueryResult ours;
  ours.status = QueryStatus::optimal;
  ours.values.energy_j = 3.5077255871446;
  PrismQueryResult prism;
  prism.method = "lp";
  prism.status = QueryStatus::optimal;
  prism.prism_value = 3.507725587144616;
  QueryComparison cmp = compare_query(q, ours, prism);
  EXPECT_TRUE(cmp.agree);
  EXPECT_EQ(cmp.query, "min E_energy s.t. P_targ>=0.9");
  // A strategy whose value on our MDP is off by more than the 6-digit rounding allows.
  prism.has_strategy = true;
  prism.evaluated.energy_j = 3.6;
  EXPECT_FALSE(compare_query(q, ours, prism).agree);
  // Feasibility must agree too.
  prism.has_strategy = false;
  prism.status = QueryStatus::infeasible;
  prism.prism_value = std::nan("");
  EXPECT_FALSE(compare_query(q, ours, prism).agree);
  ours.status = QueryStatus::infeasible;
  EXPECT_TRUE(compare_query(q, ours, prism).agree);
}

}  // namespace
}  // namespace tradeoff
