// The sweep's judgement of designs: dominance under the requirements on hand-made answers (each
// case decided by hand), the ranking, the CSV columns and the statuses of unfinished designs;
// and answer_requirements on a real MDP against its deterministic Pareto vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "solver/evaluator.h"
#include "solver/pareto_front.h"
#include "sweep/design_result.h"
#include "sweep/sweep_summary.h"

namespace tradeoff::sweep {
namespace {

DesignResult result(const std::string& id, bool feasible, double energy, double p_targ_max, double p_coll_min) {
  DesignResult r;
  r.id = id;
  r.answers.feasible = feasible;
  r.answers.cheapest = ObjectiveValues::unknown();
  if (feasible) r.answers.cheapest.energy_j = energy;
  r.answers.p_targ_max = p_targ_max;
  r.answers.p_coll_min = p_coll_min;
  return r;
}

TEST(SweepDominance, DecidedByHand) {
  const DesignResult a = result("a", true, 100, 0.99, 0.01);
  const DesignResult cheaper = result("b", true, 90, 0.99, 0.01);
  const DesignResult tradeoff = result("c", true, 90, 0.98, 0.01);  // cheaper but a lower best P_targ
  const DesignResult same = result("d", true, 100 * (1 + 1e-12), 0.99, 0.01);  // equal up to LP rounding
  const DesignResult infeasible = result("e", false, 0, 0.9, 0.05);
  EXPECT_TRUE(dominates_under_requirements(cheaper, a));
  EXPECT_FALSE(dominates_under_requirements(a, cheaper));
  EXPECT_FALSE(dominates_under_requirements(tradeoff, a));
  EXPECT_FALSE(dominates_under_requirements(a, tradeoff));
  EXPECT_FALSE(dominates_under_requirements(same, a));
  EXPECT_FALSE(dominates_under_requirements(a, same));
  EXPECT_TRUE(dominates_under_requirements(a, infeasible));
  EXPECT_FALSE(dominates_under_requirements(infeasible, a));
  EXPECT_FALSE(dominates_under_requirements(infeasible, result("f", false, 0, 0.8, 0.1)));
  // NaN (a requirement alone cannot be met) is worse than any value.
  EXPECT_TRUE(dominates_under_requirements(a, result("g", true, 100, std::nan(""), 0.01)));
}

TEST(SweepSummary, RankingStatusesAndCsv) {
  SweepPlan plan;
  plan.name = "t";
  plan.parameter_names = {"x"};
  plan.parameter_numeric = {true};
  plan.requirements_text = "P_targ>=0.9";
  for (int i = 0; i < 5; ++i) {
    Design d;
    d.id = "d" + std::to_string(i + 1);
    d.index = static_cast<std::size_t>(i);
    d.parameters = {std::to_string(i)};
    plan.designs.push_back(d);
  }
  std::vector<SweepRow> rows(5);
  for (std::size_t i = 0; i < 5; ++i) rows[i].design = &plan.designs[i];
  rows[0].status = DesignStatus::done;
  rows[0].result = result("d1", true, 120, 0.99, 0.01);
  rows[1].status = DesignStatus::done;
  rows[1].result = result("d2", true, 100, 0.99, 0.01);
  rows[2].status = DesignStatus::failed;
  rows[2].failure = "exit code 2";
  rows[2].log = "logs/d3.log";
  rows[3].status = DesignStatus::done;
  rows[3].result = result("d4", false, 0, 0.5, 0.2);
  // rows[4]: not run
  const SweepSummary s = summarize_sweep(plan, rows);
  EXPECT_EQ(s.done(), 3u);
  EXPECT_EQ(s.failed(), 1u);
  EXPECT_EQ(s.ranking, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(s.dominated_by[0], (std::vector<std::size_t>{1}));
  EXPECT_TRUE(s.dominated_by[1].empty());
  EXPECT_EQ(s.dominated_by[3], (std::vector<std::size_t>{0, 1}));
  std::ostringstream csv;
  write_sweep_csv(s, csv);
  std::istringstream lines(csv.str());
  std::vector<std::string> rows_text;
  for (std::string l; std::getline(lines, l);) rows_text.push_back(l);
  ASSERT_EQ(rows_text.size(), 6u);
  auto fields = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.push_back("");
    return f;
  };
  const auto header = fields(rows_text[0]);
  for (std::size_t r = 1; r < rows_text.size(); ++r) EXPECT_EQ(fields(rows_text[r]).size(), header.size()) << rows_text[r];
  EXPECT_EQ(fields(rows_text[1])[2], "done");
  EXPECT_EQ(fields(rows_text[1])[4], "120");
  EXPECT_EQ(fields(rows_text[1]).back(), "d2");
  EXPECT_EQ(fields(rows_text[3])[2], "failed");
  EXPECT_EQ(fields(rows_text[4])[3], "no");
  EXPECT_EQ(fields(rows_text[5])[2], "not run");
  const std::string md = sweep_markdown(s, {});
  EXPECT_NE(md.find("**Best design: d2**"), std::string::npos) << md;
  EXPECT_NE(md.find("logs/d3.log"), std::string::npos) << md;
  EXPECT_NE(md.find("cannot meet the requirements (1)"), std::string::npos) << md;
}

TEST(SweepSummary, SavingsAgainstOwnAndACommonSigmaOn) {
  SweepPlan plan;
  plan.name = "t";
  plan.parameter_names = {"module"};
  plan.parameter_numeric = {false};
  for (int i = 0; i < 3; ++i) {
    Design d;
    d.id = "d" + std::to_string(i + 1);
    d.index = static_cast<std::size_t>(i);
    d.parameters = {i == 0 ? "4 W" : (i == 1 ? "10 W" : "20 W")};
    plan.designs.push_back(d);
  }
  auto with_sigma_on = [](DesignResult r, double on_energy) {
    ObjectiveValues on = ObjectiveValues::unknown();
    on.energy_j = on_energy;
    r.sigma_on = on;
    return r;
  };
  std::vector<SweepRow> rows(3);
  for (std::size_t i = 0; i < 3; ++i) {
    rows[i].design = &plan.designs[i];
    rows[i].status = DesignStatus::done;
  }
  // d1 (4 W): 840 J against its own sigma_on of 1000 J; d2 (10 W): 980 J against 1400 J; d3 does
  // not meet the requirements and has the cheapest sigma_on, which is therefore not the reference.
  rows[0].result = with_sigma_on(result("d1", true, 840, 0.99, 0.01), 1000);
  rows[1].result = with_sigma_on(result("d2", true, 980, 0.99, 0.005), 1400);
  rows[2].result = with_sigma_on(result("d3", false, 0, 0.5, 0.2), 900);
  const SweepSummary s = summarize_sweep(plan, rows);
  ASSERT_TRUE(s.reference);
  EXPECT_EQ(*s.reference, 0u);
  const std::string md = sweep_markdown(s, {});
  EXPECT_NE(md.find("| saving vs own sigma_on | saving vs d1's sigma_on |"), std::string::npos) << md;
  EXPECT_NE(md.find("the sigma_on of d1 (1000.0 J)"), std::string::npos) << md;
  // d1: (1000 - 840) / 1000 against both; d2: (1400 - 980) / 1400 = 30.0% against its own, which
  // looks better than d1's 16.0%, and (1000 - 980) / 1000 = 2.0% against the common reference.
  EXPECT_NE(md.find("| 16.0% | 16.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 30.0% | 2.0% |"), std::string::npos) << md;
}

// On a real MDP: the cheapest schedule meeting the requirements meets them, and no Pareto vertex
// (a deterministic schedule) that meets them is cheaper; the best P_targ is at least every
// vertex's that meets the P_coll requirement.
TEST(SweepRequirements, AgreeWithTheFrontsVertices) {
  Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml");
  sc.particles = 400;
  const TriangularMdp mdp = build_mdp(sc, BuildOptions{});
  const std::vector<Constraint> req = {{Objective::p_targ, Relation::at_least, 0.97}, {Objective::p_coll, Relation::at_most, 0.03}};
  const RequirementAnswers a = answer_requirements(mdp, req, "P_targ>=0.97,P_coll<=0.03");
  ASSERT_TRUE(a.feasible);
  EXPECT_GE(a.cheapest.p_targ, 0.97 - 1e-9);
  EXPECT_LE(a.cheapest.p_coll, 0.03 + 1e-9);
  const ParetoFront front = compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy});
  std::size_t meeting = 0;
  for (const auto& v : front.vertices) {
    const ObjectiveValues& x = v.values;
    if (x.p_targ >= 0.97 && x.p_coll <= 0.03) {
      ++meeting;
      EXPECT_LE(a.cheapest.energy_j, x.energy_j + 1e-6);
    }
    if (x.p_coll <= 0.03) {
      EXPECT_GE(a.p_targ_max, x.p_targ - 1e-9);
    }
    if (x.p_targ >= 0.97) {
      EXPECT_LE(a.p_coll_min, x.p_coll + 1e-9);
    }
  }
  EXPECT_GT(meeting, 0u);
  const RequirementAnswers none = answer_requirements(mdp, {{Objective::p_targ, Relation::at_least, 1.5}}, "P_targ>=1.5");
  EXPECT_FALSE(none.feasible);
  EXPECT_TRUE(std::isnan(none.p_targ_max) || none.p_targ_max <= 1.0);
}

}  // namespace
}  // namespace tradeoff::sweep
