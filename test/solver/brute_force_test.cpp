// Brute force: on random small acyclic MDPs (general and triangular), enumerate every
// deterministic schedule and check the computed front against them: every vertex is achieved
// by some schedule, none is dominated, and every schedule's vector lies in the downward closure
// of the vertex set (an LP). Together these say the vertex set is exactly the front's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/front_lp.h"
#include "solver/front_membership.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

void check_against_brute_force(const TriangularMdp& mdp, const std::vector<Objective>& objectives) {
  const ParetoFront f = compute_pareto_front(mdp, objectives);
  ASSERT_TRUE(f.stats.complete);
  ASSERT_FALSE(f.vertices.empty());
  std::vector<CostPoint> all;
  test::for_each_deterministic(mdp, [&](const std::vector<std::uint8_t>& c) {
    all.push_back(normalized_cost(f, test::evaluate_choices(mdp, c)));
  });
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const std::vector<CostPoint> vertices = normalized_vertices(f);
  const std::size_t d = objectives.size();
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    double nearest = 1e300;
    for (const CostPoint& y : all) {
      double dist = 0.0;
      bool weakly_better = true, strictly = false;
      for (std::size_t k = 0; k < d; ++k) {
        dist = std::max(dist, std::abs(y[k] - vertices[v][k]));
        if (y[k] > vertices[v][k] + 1e-12) weakly_better = false;
        if (y[k] < vertices[v][k] - 1e-9) strictly = true;
      }
      nearest = std::min(nearest, dist);
      EXPECT_FALSE(weakly_better && strictly) << "vertex " << v << " is dominated by a schedule";
    }
    EXPECT_LE(nearest, 1e-12) << "vertex " << v << " is achieved by no deterministic schedule";
  }
  for (const CostPoint& y : all) EXPECT_TRUE(in_downward_closure(vertices, y, 1e-9));
}

TEST(ParetoFrontBruteForce, RandomGeneralMdps) {
  const std::vector<std::vector<Objective>> sets = {
      {Objective::p_targ, Objective::e_energy},
      {Objective::p_coll, Objective::e_duration},
      {Objective::p_targ, Objective::p_coll, Objective::e_energy},
      {Objective::e_energy, Objective::e_energy_loc, Objective::e_duration},
      {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration}};
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    RandomAcyclicOptions o;
    o.decision_states = 6;
    o.max_choices = 3;
    o.seed = seed;
    const TriangularMdp mdp = random_acyclic_mdp(o);
    for (const auto& objectives : sets) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(objectives.size()) + " objectives");
      check_against_brute_force(mdp, objectives);
    }
  }
}

TEST(ParetoFrontBruteForce, RandomTriangularMdps) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 4;
    o.particles = 40;  // coarse counts make ties and coincident points likely
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    ASSERT_EQ(mdp.check(), "");
    for (const auto& objectives : std::vector<std::vector<Objective>>{
             {Objective::p_targ, Objective::p_coll, Objective::e_energy},
             {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration},
             {Objective::p_targ, Objective::e_energy_loc}}) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      check_against_brute_force(mdp, objectives);
    }
  }
}

}  // namespace
}  // namespace tradeoff
