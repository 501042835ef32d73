// The pareto report with several localization modules: one sigma_on per module (sigma_on:NAME),
// each evaluated independently of the report, placed against the front, in the table, and in
// pareto.json with its schedule's action labels; the saved percentages are relative to the first
// module's sigma_on. One module: the names and rows of the paper.
#include "solver/pareto_report.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solver/front_membership.h"
#include "solver/random_mdp.h"
#include "solver/reference_schedules.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

TEST(ParetoReport, OneSigmaOnPerModuleWithItsOwnValues) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(6, 4));
  const ParetoReport r = make_pareto_report(mdp, compute_pareto_front(mdp, kThree));
  ASSERT_TRUE(r.sigma_on && r.sigma_off);
  ASSERT_EQ(r.more_sigma_on.size(), 1u);
  EXPECT_EQ(r.sigma_on->name, "sigma_on:gnss");
  EXPECT_EQ(r.more_sigma_on[0].name, "sigma_on:lidar");
  const ObjectiveValues gnss = test::evaluate_choices(mdp, sigma_on_choices(mdp, 0));
  const ObjectiveValues lidar = test::evaluate_choices(mdp, sigma_on_choices(mdp, 1));
  EXPECT_NEAR(r.sigma_on->values.energy_j, gnss.energy_j, 1e-9 * gnss.energy_j);
  EXPECT_NEAR(r.more_sigma_on[0].values.energy_j, lidar.energy_j, 1e-9 * lidar.energy_j);
  EXPECT_NEAR(r.more_sigma_on[0].values.p_targ, lidar.p_targ, 1e-12);
  // The lidar costs more power and boots longer: its sigma_on spends more than the gnss's.
  EXPECT_GT(lidar.energy_loc_j, gnss.energy_loc_j);
  EXPECT_EQ(r.more_sigma_on[0].pareto_optimal, is_pareto_optimal(r.front, lidar));

  const std::string table = pareto_table(r);
  EXPECT_NE(table.find("sigma_on:gnss "), std::string::npos) << table;
  EXPECT_NE(table.find("sigma_on:lidar "), std::string::npos) << table;
  EXPECT_NE(table.find("relative to sigma_on:gnss"), std::string::npos) << table;
  // The lidar row's saved energy, relative to the gnss's sigma_on.
  const std::string saved = fmt::format("{:.1f}", 100.0 * (1.0 - lidar.energy_j / gnss.energy_j));
  std::istringstream lines(table);
  std::string line;
  bool found = false;
  while (std::getline(lines, line))
    if (line.rfind("sigma_on:lidar", 0) == 0) {
      found = true;
      EXPECT_NE(line.find(" " + saved + " "), std::string::npos) << line << " expected " << saved;
    }
  EXPECT_TRUE(found) << table;

  std::ostringstream out;
  write_pareto_json(r, mdp, out);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["modules"], (nlohmann::json{"gnss", "lidar"}));
  EXPECT_EQ(j["sigma_on_reference"], "sigma_on:gnss");
  ASSERT_EQ(j["sigma_on_by_module"].size(), 2u);
  EXPECT_EQ(j["sigma_on_by_module"][1]["module"], "lidar");
  EXPECT_DOUBLE_EQ(j["sigma_on_by_module"][1]["values"]["E_energy"].get<double>(), r.more_sigma_on[0].values.energy_j);
  EXPECT_DOUBLE_EQ(j["sigma_on"]["values"]["E_energy"].get<double>(), r.sigma_on->values.energy_j);
  // sigma_on:lidar's schedule: on:lidar at s_0^0 and at every s_i^{i,lidar}; row i lists s_i^0,
  // then s_i^{j,m} for j = 1..i and both modules.
  const auto& rows = j["sigma_on_by_module"][1]["schedule"];
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], (nlohmann::json{"on:lidar"}));
  for (int i = 1; i < 6; ++i) {
    ASSERT_EQ(rows[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(1 + 2 * i));
    EXPECT_EQ(rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(2 * i)], "on:lidar");   // s_i^{i,lidar}
    EXPECT_EQ(rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(2 * i - 1)], "on:gnss"); // s_i^{i,gnss}: its own on
  }
  for (const auto& v : j["vertices"]) EXPECT_TRUE(v.contains("sigma_on_of"));
}

TEST(ParetoReport, OneModuleKeepsThePapersNames) {
  RandomTriangularOptions o;
  o.waypoints = 6;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport r = make_pareto_report(mdp, compute_pareto_front(mdp, kThree));
  EXPECT_EQ(r.sigma_on->name, "sigma_on");
  EXPECT_TRUE(r.more_sigma_on.empty());
  const std::string table = pareto_table(r);
  EXPECT_EQ(table.rfind("schedule     ", 0), 0u) << table;  // the 12-wide first column
  EXPECT_EQ(table.find("relative to"), std::string::npos);
  std::ostringstream out;
  write_pareto_json(r, mdp, out);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_FALSE(j.contains("sigma_on_by_module"));
  EXPECT_FALSE(j.contains("modules"));
  EXPECT_FALSE(j["vertices"][0].contains("sigma_on_of"));
  EXPECT_EQ(j["sigma_on"]["schedule"][1], (nlohmann::json{"sbo", "on"}));
}

}  // namespace
}  // namespace tradeoff
