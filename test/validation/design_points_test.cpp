// The schedules `run` validates: when P_targ >= the trade-off floor cannot be met, the fallback is
// the closest point, and no schedule dominates it: no Pareto vertex is at least as good in P_targ,
// P_coll and E_energy and better in one, and an LP over all schedules asked for less energy at
// its P_targ and P_coll finds none. Checked on synthetic MDPs where the floor is out of reach.
#include "validation/design_points.h"

#include <gtest/gtest.h>

#include <array>

#include "solver/off_path.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/schedule.h"
#include "solver/query.h"
#include "solver/random_mdp.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

// Better by more than GLPK's tolerance (about 1e-7 of a range): 1e-7 in a probability, 1e-6 relative
// in energy.
bool dominates(const ObjectiveValues& a, const ObjectiveValues& b) {
  const double tp = 1e-7, te = 1e-6 * std::max(1.0, b.energy_j);
  const bool no_worse = a.p_targ >= b.p_targ - tp && a.p_coll <= b.p_coll + tp && a.energy_j <= b.energy_j + te;
  const bool better = a.p_targ > b.p_targ + tp || a.p_coll < b.p_coll - tp || a.energy_j < b.energy_j - te;
  return no_worse && better;
}

// n = 2, N = 100. Three schedules reach the target with 0.9 (and collide with 0.1): on, on for
// 10 + on_on J; on, off for 10 + on_off J; off, sbo for 10 + off_sbo J. sigma_off (off, off)
// reaches it with 0.5. So P_targ >= 0.97 cannot be met, the closest point has P_targ 0.9, and by
// hand the cheapest of the three is the one no schedule dominates.
TriangularMdp three_ways_to_the_best_p_targ(double on_on, double on_off, double off_sbo) {
  TriangularMdp mdp(2, 100);
  auto tr = [](StateId t, std::uint64_t k) { return Transition{t, k, static_cast<double>(k) / 100.0}; };
  const auto s = [&](int i, int j) { return mdp.decision_state(i, j); };
  mdp.state(s(0, 0)).choices = {Choice{Action::on, {tr(s(1, 1), 100)}, 10.0, 4.0, 1.0},
                                Choice{Action::off, {tr(s(1, 0), 100)}, 10.0, 0.0, 1.0}};
  mdp.state(s(1, 1)).choices = {Choice{Action::on, {tr(s(2, 2), 100)}, on_on, 4.0, 1.0},
                                Choice{Action::off, {tr(s(2, 1), 100)}, on_off, 0.0, 1.0}};
  mdp.state(s(1, 0)).choices = {Choice{Action::off, {tr(s(2, 0), 100)}, 1.0, 0.0, 1.0},
                                Choice{Action::sbo, {tr(s(2, 2), 100)}, off_sbo, 4.0, 1.0}};
  const Choice good{Action::end, {tr(mdp.targ(), 90), tr(mdp.coll(), 10)}};
  mdp.state(s(2, 2)).choices = {good};
  mdp.state(s(2, 1)).choices = {good};
  mdp.state(s(2, 0)).choices = {Choice{Action::end, {tr(mdp.targ(), 50), tr(mdp.free(), 50)}}};
  for (StateId t = 0; t < mdp.state_count(); ++t) mdp.state(t).reached = 100;
  for (StateId t : {mdp.coll(), mdp.targ(), mdp.free()}) mdp.state(t).choices = {Choice{Action::stay, {tr(t, 100)}}};
  return mdp;
}

TEST(DesignPoints, InfeasibleTradeoffIsTheCheapestOfTheClosestPoints) {
  // Each of the three ways the cheapest in turn.
  const std::vector<std::array<double, 3>> costs = {{5, 20, 30}, {30, 5, 20}, {20, 30, 5}};
  for (const auto& c : costs) {
    SCOPED_TRACE(::testing::Message() << c[0] << " " << c[1] << " " << c[2]);
    const TriangularMdp mdp = three_ways_to_the_best_p_targ(c[0], c[1], c[2]);
    ASSERT_EQ(mdp.check(), "");
    const DesignAnalysis a = compute_design_points(mdp, kThree, DesignOptions{});
    const DesignPoint& t = a.points[3];
    ASSERT_EQ(t.name, "tradeoff");
    EXPECT_FALSE(t.feasible);
    EXPECT_NEAR(t.values.p_targ, 0.9, 1e-9);
    EXPECT_NEAR(t.values.p_coll, 0.1, 1e-9);
    EXPECT_NEAR(t.values.energy_j, 10.0 + 5.0, 1e-6);
  }
}

TEST(DesignPoints, InfeasibleTradeoffFallsBackToAPointNoScheduleDominates) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    RandomTriangularOptions o;
    o.waypoints = 8;
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    const ParetoFront front = compute_pareto_front(mdp, kThree);
    double max_p_targ = 0.0;
    for (const ParetoVertex& v : front.vertices) max_p_targ = std::max(max_p_targ, v.values.p_targ);
    ASSERT_LT(max_p_targ, 0.999);
    DesignOptions options;
    options.tradeoff_min_p_targ = 0.999;  // out of reach
    const DesignAnalysis a = compute_design_points(mdp, kThree, options);
    ASSERT_EQ(a.points.size(), 4u);
    const DesignPoint& t = a.points[3];
    ASSERT_EQ(t.name, "tradeoff");
    EXPECT_FALSE(t.feasible);
    EXPECT_NE(t.description.find("no schedule dominates it"), std::string::npos) << t.description;
    // The closest point reaches the best P_targ there is.
    EXPECT_NEAR(t.values.p_targ, max_p_targ, 1e-7);
    for (std::size_t k = 0; k < front.vertices.size(); ++k)
      EXPECT_FALSE(dominates(front.vertices[k].values, t.values))
          << "vertex " << k + 1 << " dominates the fallback: " << front.vertices[k].values.energy_j << " J against "
          << t.values.energy_j << " J";
    // Nothing cheaper at its probabilities, and nothing safer at its P_targ and energy.
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, t.values.p_targ - 1e-9},
                     {Objective::p_coll, Relation::at_most, t.values.p_coll + 1e-9}};
    const QueryResult cheaper = solve_query(mdp, q);
    ASSERT_EQ(cheaper.status, QueryStatus::optimal);
    EXPECT_GE(cheaper.lp_value, t.values.energy_j - 1e-6 * t.values.energy_j);
    q.optimize = Objective::p_coll;
    q.constraints = {{Objective::p_targ, Relation::at_least, t.values.p_targ - 1e-9},
                     {Objective::e_energy, Relation::at_most, t.values.energy_j * (1 + 1e-9)}};
    const QueryResult safer = solve_query(mdp, q);
    ASSERT_EQ(safer.status, QueryStatus::optimal);
    EXPECT_GE(safer.lp_value, t.values.p_coll - 1e-7);
  }
}

}  // namespace
}  // namespace tradeoff

namespace tradeoff {
namespace {

// With several modules `run` also validates every module's sigma_on and, per module, the
// trade-off point with that module alone: it switches on no other module on its path, and the
// joint trade-off point, which may use all of them, costs no more than any of them where both
// meet the floor.
TEST(DesignPoints, EveryModuleAloneIsAPointOfItsOwn) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const TriangularMdp mdp = random_triangular_mdp(two_module_options(6, seed, 2000));
    // A floor between sigma_off's P_targ and the best sigma_on's, so that meeting it takes a module.
    DesignOptions o;
    const DesignAnalysis first = compute_design_points(mdp, kThree, o);
    double best_on = first.report.sigma_on->values.p_targ;
    for (const ReferencePoint& r : first.report.more_sigma_on) best_on = std::max(best_on, r.values.p_targ);
    o.tradeoff_min_p_targ = 0.5 * (first.report.sigma_off->values.p_targ + best_on);
    const DesignAnalysis a = compute_design_points(mdp, kThree, o);
    std::vector<std::string> names;
    for (const DesignPoint& p : a.points) names.push_back(p.name);
    const std::string b = mdp.module_names()[1];
    ASSERT_EQ(names.size(), 7u);
    EXPECT_EQ(names[4], "sigma_on_" + b);
    EXPECT_EQ(names[5], "tradeoff_" + mdp.module_names()[0]);
    EXPECT_EQ(names[6], "tradeoff_" + b);
    const DesignPoint& joint = a.points[3];
    for (int m = 0; m < 2; ++m) {
      const DesignPoint& alone = a.points[5 + static_cast<std::size_t>(m)];
      const Policy policy = policy_from_schedule(mdp, alone.schedule);
      const std::vector<bool> reached = states_reached(mdp, policy);
      std::size_t own = 0;
      for (StateId s = 0; s < mdp.state_count(); ++s) {
        if (!reached[s] || mdp.state(s).kind != StateKind::decision) continue;
        for (std::size_t k = 0; k < mdp.state(s).choices.size(); ++k) {
          const Choice& c = mdp.state(s).choices[k];
          if (policy.probability(s, k) <= 0.0 || (c.action != Action::on && c.action != Action::sbo)) continue;
          EXPECT_EQ(c.module, m) << "seed " << seed << ": " << alone.name << " takes " << mdp.action_label(c)
                                 << " at " << mdp.state_label(s);
          ++own;
        }
      }
      EXPECT_GT(own, 0u) << alone.name;
      if (alone.feasible && joint.feasible) {
        EXPECT_LE(joint.values.energy_j, alone.values.energy_j * (1 + 1e-9) + 1e-9);
      }
      // Evaluated on the whole MDP as written: the values the restricted LP promised.
      EXPECT_NEAR(evaluate_policy(mdp, policy).energy_j, alone.values.energy_j, 1e-6 * alone.values.energy_j);
    }
  }
}

}  // namespace
}  // namespace tradeoff
