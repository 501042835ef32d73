// Result values, PRISM's two-objective Pareto list and PRISM-games' Pareto set, parsed from the
// real logs and compared with the tiny model's exact answers (hand-checked by an LP, see
// test/data/prism/README.md): vertices (E, P_targ, P_coll) = (1.9, 0.855, 0.145),
// (2.35, 0.891, 0.1), (3.5, 0.8, 0), (5.0, 0.98, 0.02); query 1 = 3.5077255871446...
#include "driver/prism_results.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

using test::games_fixture;
using test::prism_fixture;
using test::slurp;
using ::testing::HasSubstr;

std::vector<std::vector<double>> sorted(std::vector<std::vector<double>> points) {
  std::sort(points.begin(), points.end());
  return points;
}

TEST(PrismResults, NumericalQueryResult) {
  auto path = prism_fixture("out_p1.log");
  PrismValue v = single_result(read_prism_log(path), path);
  EXPECT_EQ(v.kind, PrismValue::Kind::number);
  EXPECT_DOUBLE_EQ(v.number, 3.5077255871446225);
  EXPECT_FALSE(v.infeasible());
  // The LP method agrees to 1e-12.
  auto lp = prism_fixture("out_p1_lp.log");
  EXPECT_NEAR(single_result(read_prism_log(lp), lp).number, 3.5077255871446, 1e-12);
}

TEST(PrismResults, NaNMeansInfeasible) {
  for (const char* name : {"out_infeasible.log", "out_infeasible_lp.log"}) {
    auto path = prism_fixture(name);
    PrismValue v = single_result(read_prism_log(path), path);
    EXPECT_TRUE(v.infeasible()) << name;
  }
}

TEST(PrismResults, BooleanResults) {
  auto path = prism_fixture("out_p3.log");
  PrismValue v = single_result(read_prism_log(path), path);
  EXPECT_EQ(v.kind, PrismValue::Kind::boolean);
  EXPECT_EQ(v.number, 1.0);
  auto games = games_fixture("outg_infeasible.log");
  EXPECT_EQ(single_result(read_prism_log(games), games).number, 0.0);
}

TEST(PrismResults, ValueWithTrailingComment) {
  EXPECT_DOUBLE_EQ(parse_result_value("0.25 (value in the initial state)", "f", 1).number, 0.25);
  EXPECT_TRUE(std::isinf(parse_result_value("Infinity", "f", 1).number));
  EXPECT_THROW(parse_result_value("3.5 garbage", "f", 1), InputError);
  EXPECT_THROW(parse_result_value("", "f", 1), InputError);
  EXPECT_THROW(parse_result_value("[(1, 2)]", "f", 1), InputError);
}

TEST(PrismResults, MissingResultNamesTheLog) {
  auto path = prism_fixture("out_p4.log");
  try {
    single_result(read_prism_log(path), path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.what(), HasSubstr("no 'Result:' line"));
  }
}

TEST(PrismResults, TwoObjectiveParetoListInPropertyOrder) {
  auto path = prism_fixture("out_p2.log");
  PrismLog log = read_prism_log(path);
  ASSERT_EQ(log.results.size(), 1u);
  auto points = parse_pareto_list(log.results[0].text, path, log.results[0].line);
  ASSERT_EQ(points.size(), 3u);
  // (energy, P_targ): the three upper-left vertices of the tiny model's 2-D front.
  std::vector<std::vector<double>> expected = {{1.9, 0.855}, {2.35, 0.891}, {5.0, 0.98}};
  auto got = sorted(points);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(got[k].size(), 2u);
    EXPECT_NEAR(got[k][0], expected[k][0], 1e-12);
    EXPECT_NEAR(got[k][1], expected[k][1], 1e-12);
  }
  // The -exportpareto file holds the same list.
  auto file = prism_fixture("pareto_p2.txt");
  EXPECT_EQ(parse_pareto_list(slurp(file), file, 1), points);
}

TEST(PrismResults, MalformedParetoListsAreRejectedWithLine) {
  EXPECT_THROW(parse_pareto_list("[(1, 2), (3)]", "f", 4), InputError);
  EXPECT_THROW(parse_pareto_list("[(1, 2) (3, 4)]", "f", 4), InputError);
  EXPECT_THROW(parse_pareto_list("[(1, 2)", "f", 4), InputError);
  EXPECT_THROW(parse_pareto_list("(1, 2)", "f", 4), InputError);
  EXPECT_TRUE(parse_pareto_list("[]", "f", 4).empty());
  try {
    parse_pareto_list("[(1, x)]", "run.log", 7);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.field(), "Pareto curve");
  }
}

TEST(PrismResults, GamesParetoSetExactWithEpsilonZero) {
  auto path = games_fixture("outg_p1_pareto_eps0.log");
  GamesParetoSet set = parse_games_pareto_set(slurp(path), path);
  std::vector<std::vector<double>> expected = {
      {1.9, 0.855, 0.145}, {2.35, 0.891, 0.1}, {3.5, 0.8, 0.0}, {5.0, 0.98, 0.02}};
  auto got = sorted(set.vertices);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(got[k][d], expected[k][d], 5e-5);
  }
  // Rays point to the worse side of each objective: more energy, less P_targ, more P_coll.
  EXPECT_EQ(sorted(set.rays), sorted({{0, -1, 0}, {0, 0, 1}, {1, 0, 0}}));
}

TEST(PrismResults, GamesParetoSetDefaultEpsilonShiftsEveryVertex) {
  auto path = games_fixture("outg_p1_pareto.log");
  GamesParetoSet set = parse_games_pareto_set(slurp(path), path);
  auto got = sorted(set.vertices);
  std::vector<std::vector<double>> exact = {
      {1.9, 0.855, 0.145}, {2.35, 0.891, 0.1}, {3.5, 0.8, 0.0}, {5.0, 0.98, 0.02}};
  ASSERT_EQ(got.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(got[k][0], exact[k][0] + 0.01, 5e-5);
    EXPECT_NEAR(got[k][1], exact[k][1] - 0.01, 5e-5);
    EXPECT_NEAR(got[k][2], exact[k][2] + 0.01, 5e-5);
  }
}

TEST(PrismResults, GamesParetoSetTwoObjectives) {
  auto path = games_fixture("outg_p2_pareto.log");
  GamesParetoSet set = parse_games_pareto_set(slurp(path), path);
  EXPECT_EQ(sorted(set.vertices), sorted({{1.9, 0.855}, {2.35, 0.891}, {5.0, 0.98}}));
  EXPECT_EQ(set.rays.size(), 2u);
}

TEST(PrismResults, GamesParetoSetSpanningLines) {
  std::string text =
      "Resulting Pareto set:\nmaxcorners=2. state 0:\n[r:[1.0000, 0.0000]\n[1.5000, 0.2500]\n"
      "[2.0000, 0.5000]]\n";
  GamesParetoSet set = parse_games_pareto_set(text, "f");
  EXPECT_EQ(set.vertices, (std::vector<std::vector<double>>{{1.5, 0.25}, {2.0, 0.5}}));
  EXPECT_EQ(set.rays.size(), 1u);
}

TEST(PrismResults, GamesParetoSetMissingOrBroken) {
  auto path = games_fixture("outg_p3.log");
  EXPECT_THROW(parse_games_pareto_set(slurp(path), path), InputError);
  EXPECT_THROW(parse_games_pareto_set("Resulting Pareto set:\nstate 0:\n[[1.0, 2.0]", "f"),
               InputError);
  EXPECT_THROW(parse_games_pareto_set("Resulting Pareto set:\n[[1.0, 2.0][3.0]]", "f"),
               InputError);
  EXPECT_THROW(parse_games_pareto_set("Resulting Pareto set:\n[r:[1.0, 0.0]]", "f"), InputError);
  try {
    parse_games_pareto_set("a\nb\nResulting Pareto set:\n[[1.0, zz]]", "run.log");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run.log");
    EXPECT_EQ(e.line(), 4);
  }
}

}  // namespace
}  // namespace tradeoff

namespace tradeoff {
namespace {

// PRISM-games on the exported tiny scenario (objectives P_targ, P_coll, E_energy): the three
// vertices the embedded solver finds exactly — (1, 0, 1217.18125), (0.999, 0.001,
// 1114.96890625), (0.9915, 0.0085, 1009.9936875) — to the 4 printed decimals.
TEST(PrismResults, GamesParetoSetOfExportedTinyScenario) {
  auto path = games_fixture("tiny-scenario/pareto_3obj_eps0.log");
  GamesParetoSet set = parse_games_pareto_set(slurp(path), path);
  auto got = sorted(set.vertices);
  std::vector<std::vector<double>> exact = {
      {0.9915, 0.0085, 1009.9936875}, {0.999, 0.001, 1114.96890625}, {1.0, 0.0, 1217.18125}};
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(got[k][d], exact[k][d], 5e-5) << k << "," << d;
  }
  // Rays: less P_targ, more P_coll, more energy are all achievable (downward closure).
  EXPECT_EQ(sorted(set.rays), sorted({{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}));
}

TEST(PrismResults, GamesDefaultEpsilonOnExportedTinyScenario) {
  // Property order E_energy, P_targ, P_coll here; every vertex 0.01 worse in each objective.
  auto path = games_fixture("tiny-scenario/pareto_3obj_default_eps.log");
  auto got = sorted(parse_games_pareto_set(slurp(path), path).vertices);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_NEAR(got[0][0], 1009.9936875 + 0.01, 5e-5);
  EXPECT_NEAR(got[0][1], 0.9915 - 0.01, 5e-5);
  EXPECT_NEAR(got[0][2], 0.0085 + 0.01, 5e-5);
}

TEST(PrismResults, TimeoutKilledLogsHaveNoAnswer) {
  auto games = games_fixture("tiny-scenario/timeout_killed.log");
  EXPECT_THROW(parse_games_pareto_set(slurp(games), games), InputError);
  auto prism = prism_fixture("tiny-scenario/timeout_killed.log");
  PrismLog log = read_prism_log(prism);
  EXPECT_EQ(log.version, "4.10.2-dev");
  EXPECT_THROW(single_result(log, prism), InputError);
}

TEST(PrismResults, LpAndValueIterationOfExportedTinyScenario) {
  auto lp = prism_fixture("tiny-scenario/lp_min_energy.log");
  auto vi = prism_fixture("tiny-scenario/vi_min_energy.log");
  double a = single_result(read_prism_log(lp), lp).number;
  double b = single_result(read_prism_log(vi), vi).number;
  EXPECT_DOUBLE_EQ(a, 1068.779809999956);
  EXPECT_NEAR(a, b, 1e-6);
}

}  // namespace
}  // namespace tradeoff
