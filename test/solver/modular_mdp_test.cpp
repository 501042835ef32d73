// MDPs with several localization modules (states s_i^{j,m}, actions on:m / sbo:m): they keep the
// structure rules, survive mdp.json, and the solver's front is exact on them (brute force). Two
// copies of one module give the one-module front; a module that costs more for the same laws
// is in the support of no vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "abstraction/mdp_json.h"
#include "common/input_error.h"
#include "solver/front_membership.h"
#include "solver/off_path.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

RandomTriangularOptions two_modules(int waypoints, std::uint64_t seed) { return two_module_options(waypoints, seed, 40); }

TEST(ModularMdp, RandomOnesKeepTheStructureRulesAndSurviveMdpJson) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TriangularMdp mdp = random_triangular_mdp(two_modules(6, seed));
    ASSERT_EQ(mdp.check(), "");
    const auto defect = mdp.structure_defect();
    ASSERT_FALSE(defect.has_value()) << defect->problem;
    std::size_t sbo_to_other = 0;  // boots of the module that did not localize last
    for (const MdpState& st : mdp.states())
      for (const Choice& c : st.choices)
        if (c.action == Action::sbo && st.j >= 1 && c.module != st.m) ++sbo_to_other;
    EXPECT_GT(sbo_to_other, 0u);
    std::ostringstream out;
    write_mdp_json(mdp, out);
    std::istringstream in(out.str());
    const TriangularMdp back = read_mdp_json(in, "mdp.json");
    EXPECT_EQ(back.modules(), 2);
    std::ostringstream again;
    write_mdp_json(back, again);
    EXPECT_EQ(again.str(), out.str());
    EXPECT_NE(out.str().find("\"on:lidar\""), std::string::npos);
    EXPECT_NE(out.str().find("\"modules\""), std::string::npos);
  }
}

TEST(ModularMdp, StructureRulesCatchAWrongModule) {
  TriangularMdp mdp = random_triangular_mdp(two_modules(4, 3));
  // on at s_2^{2,gnss} with the lidar: the lidar is not on there.
  MdpState& st = mdp.state(mdp.decision_state(2, 2, 0));
  ASSERT_EQ(st.choices[0].action, Action::on);
  st.choices[0].module = 1;
  auto defect = mdp.structure_defect();
  ASSERT_TRUE(defect.has_value());
  EXPECT_NE(defect->problem.find("on:lidar is not offered at s_2^2,gnss"), std::string::npos) << defect->problem;

  // off that changes the module that localized last.
  TriangularMdp other = random_triangular_mdp(two_modules(4, 3));
  MdpState& s3 = other.state(other.decision_state(3, 1, 1));
  for (Choice& c : s3.choices)
    if (c.action == Action::off)
      for (Transition& t : c.transitions)
        if (t.target != other.coll()) t.target = other.decision_state(4, 1, 0);
  defect = other.structure_defect();
  ASSERT_TRUE(defect.has_value());
  EXPECT_NE(defect->problem.find("expected s_4^1,lidar or coll"), std::string::npos) << defect->problem;

  // mdp.json that lists a module twice, or an action for a module it does not have.
  std::ostringstream out;
  write_mdp_json(random_triangular_mdp(two_modules(2, 1)), out);
  std::string text = out.str();
  const std::size_t names = text.find("\"lidar\"");
  ASSERT_NE(names, std::string::npos);
  std::string twice = text;
  twice.replace(names, 7, "\"gnss\"");
  std::istringstream in1(twice);
  EXPECT_THROW(read_mdp_json(in1, "mdp.json"), InputError);
  std::string unknown = text;
  unknown.replace(unknown.find("\"on:lidar\""), 10, "\"on:uwb\"");
  std::istringstream in2(unknown);
  try {
    read_mdp_json(in2, "mdp.json");
    ADD_FAILURE() << "on:uwb was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnss, lidar"), std::string::npos) << e.what();
  }
}

TEST(ModularMdp, FrontIsExactByBruteForce) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const TriangularMdp mdp = random_triangular_mdp(two_modules(3, seed));
    for (const auto& objectives : std::vector<std::vector<Objective>>{
             {Objective::p_targ, Objective::p_coll, Objective::e_energy},
             {Objective::p_coll, Objective::e_energy_loc, Objective::e_duration}}) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const ParetoFront f = compute_pareto_front(mdp, objectives);
      ASSERT_TRUE(f.stats.complete);
      std::vector<CostPoint> all;
      test::for_each_deterministic(mdp, [&](const std::vector<std::uint8_t>& c) {
        all.push_back(normalized_cost(f, test::evaluate_choices(mdp, c)));
      });
      const std::vector<CostPoint> vertices = normalized_vertices(f);
      for (const CostPoint& v : vertices) {
        double nearest = 1e300;
        for (const CostPoint& y : all) {
          double dist = 0.0;
          for (std::size_t k = 0; k < v.size(); ++k) dist = std::max(dist, std::abs(y[k] - v[k]));
          nearest = std::min(nearest, dist);
        }
        EXPECT_LE(nearest, 1e-12);
      }
      for (const CostPoint& y : all) EXPECT_TRUE(in_downward_closure(vertices, y, 1e-9));
    }
  }
}

TEST(ModularMdp, TwoCopiesOfOneModuleGiveTheOneModuleFront) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomTriangularOptions one;
    one.waypoints = 7;
    one.particles = 500;
    one.seed = seed;
    RandomTriangularOptions two = one;
    RandomModule copy;
    copy.boot_time_s = one.boot_time_s;
    copy.boot_energy_j = one.boot_energy_j;
    copy.on_power_w = one.on_power_w;
    copy.name = "a";
    two.modules.push_back(copy);
    copy.name = "b";
    two.modules.push_back(copy);
    const std::vector<Objective> objectives = {Objective::p_targ, Objective::p_coll, Objective::e_energy,
                                               Objective::e_duration};
    const ParetoFront f1 = compute_pareto_front(random_triangular_mdp(one), objectives);
    const ParetoFront f2 = compute_pareto_front(random_triangular_mdp(two), objectives);
    ASSERT_EQ(f1.vertices.size(), f2.vertices.size()) << "seed " << seed;
    for (std::size_t v = 0; v < f1.vertices.size(); ++v)
      for (Objective o : objectives)
        EXPECT_NEAR(f1.vertices[v].values.get(o), f2.vertices[v].values.get(o),
                    1e-9 * (1.0 + std::abs(f1.vertices[v].values.get(o))));
  }
}

TEST(ModularMdp, AModuleThatOnlyCostsMoreIsInTheSupportOfNoVertex) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 7;
    o.particles = 500;
    o.seed = seed;
    RandomModule good;
    good.name = "good";
    RandomModule worse = good;  // same laws and boot, more power and boot energy
    worse.name = "worse";
    worse.on_power_w = good.on_power_w * 1.5;
    worse.boot_energy_j = good.boot_energy_j * 1.5;
    o.modules = {worse, good};  // listed first, so that it is not merely the first offered
    const TriangularMdp mdp = random_triangular_mdp(o);
    const ParetoFront f = compute_pareto_front(
        mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_energy_loc});
    ASSERT_GT(f.vertices.size(), 2u);
    std::size_t uses_good = 0;
    for (const ParetoVertex& v : f.vertices) {
      const std::vector<bool> reached = states_reached(mdp, Policy::deterministic(mdp, v.choice));
      for (StateId s = 0; s < mdp.state_count(); ++s) {
        if (!reached[s] || mdp.state(s).kind != StateKind::decision) continue;
        const Choice& c = mdp.state(s).choices[v.choice[s]];
        if (c.action != Action::on && c.action != Action::sbo) continue;
        EXPECT_EQ(c.module, 1) << "seed " << seed << ": a vertex uses " << mdp.action_label(c) << " at "
                               << mdp.state_label(s);
        ++uses_good;
      }
    }
    EXPECT_GT(uses_good, 0u);
  }
}

}  // namespace
}  // namespace tradeoff
