// The paper's findings on the shipped scenarios, with the real abstraction (scenarios/*.yaml at
// reduced particle counts so the suite stays fast): sigma_off is a vertex (it minimizes energy),
// and the front holds a point with sigma_on's P_targ and P_coll that costs less energy.
// The rover is excluded from "sigma_on is dominated" (both are optimal in the paper).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "solver/front_membership.h"
#include "solver/pareto_report.h"
#include "solver/query.h"

namespace tradeoff {
namespace {

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  const std::filesystem::path dir = std::filesystem::path(TRADEOFF_SOURCE_DIR) / "scenarios";
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// One test per scenario, so that ctest -j runs them side by side and names the one that fails.
class ShippedScenarios : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenarios, SigmaOffIsAVertexAndSigmaOnCanBeMatchedCheaper) {
  const std::string& path = GetParam();
  const Scenario sc = load_scenario(path);
  BuildOptions opt;
  opt.particles = std::min<std::uint64_t>(sc.particles, 500);
  opt.threads = 2;
  opt.show_progress = false;
  const TriangularMdp mdp = build_mdp(sc, opt);
  const std::vector<Objective> objectives = scenario_objectives(sc);
  const ParetoReport r = make_pareto_report(mdp, compute_pareto_front(mdp, objectives));
  ASSERT_TRUE(r.sigma_off && r.sigma_on);
  EXPECT_GE(r.sigma_off->vertex, 0) << "sigma_off is not a vertex";
  // The cheapest schedule with sigma_on's P_targ and P_coll (the LP) spends less energy.
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, r.sigma_on->values.p_targ - 1e-12},
                   {Objective::p_coll, Relation::at_most, r.sigma_on->values.p_coll + 1e-12}};
  const QueryResult best = solve_query(mdp, q);
  ASSERT_EQ(best.status, QueryStatus::optimal);
  EXPECT_LE(best.values.energy_j, r.sigma_on->values.energy_j + 1e-9);
  // The paper's unicycle and hardware cases save energy at sigma_on's safety; the rover may not,
  // and neither may the warehouse patrol, where every stretch without localization in an aisle
  // costs collisions (docs/scenarios.md): there sigma_on is a vertex.
  if (sc.model != RobotModel::rover && sc.name != "warehouse-patrol") {
    EXPECT_LT(best.values.energy_j, r.sigma_on->values.energy_j);
    EXPECT_FALSE(r.sigma_on->pareto_optimal) << "sigma_on should be dominated";
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarios, ::testing::ValuesIn(shipped_scenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace tradeoff
