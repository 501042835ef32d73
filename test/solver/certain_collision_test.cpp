// certain_collision: present exactly when no deterministic schedule (brute force) avoids
// collision, and then it names the furthest decision point a particle reaches; a "wall" put
// into random triangular MDPs at decision point w is found at w.
#include "solver/certain_collision.h"

#include <gtest/gtest.h>

#include "solver/random_mdp.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

// Every particle that would leave decision point `wall` or cross it (an sbo booting through law
// wall+1) collides instead, as on a route whose segment after waypoint `wall` runs into a wall.
TriangularMdp with_wall_after(TriangularMdp mdp, int wall) {
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    MdpState& st = mdp.state(s);
    if (st.kind != StateKind::decision || st.i > wall) continue;
    for (Choice& c : st.choices) {
      std::uint64_t to_coll = 0;
      std::vector<Transition> kept;
      for (const Transition& t : c.transitions) {
        const MdpState& target = mdp.state(t.target);
        const bool crosses = target.kind == StateKind::targ || target.kind == StateKind::free ||
                             (target.kind == StateKind::decision && target.i > wall);
        if (crosses || target.kind == StateKind::coll)
          to_coll += t.count;
        else
          kept.push_back(t);
      }
      if (to_coll > 0) kept.push_back({mdp.coll(), to_coll, static_cast<double>(to_coll) / mdp.particles()});
      std::sort(kept.begin(), kept.end(), [](const Transition& a, const Transition& b) { return a.target < b.target; });
      c.transitions = kept;
    }
  }
  return mdp;
}

// The most probability of not colliding any deterministic schedule reaches (brute force).
double best_survival(const TriangularMdp& mdp) {
  double best = 0.0;
  test::for_each_deterministic(mdp, [&](const std::vector<std::uint8_t>& c) {
    best = std::max(best, 1.0 - test::evaluate_choices(mdp, c).p_coll);
  });
  return best;
}

TEST(CertainCollision, AbsentWhenSomeScheduleSurvives) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 4;
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    ASSERT_GT(best_survival(mdp), 0.0);
    EXPECT_FALSE(certain_collision(mdp).has_value()) << "seed " << seed;
  }
}

TEST(CertainCollision, AWallIsFoundWhereItStands) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    for (int wall = 0; wall < 4; ++wall) {
      RandomTriangularOptions o;
      o.waypoints = 4;
      o.seed = seed;
      const TriangularMdp mdp = with_wall_after(random_triangular_mdp(o), wall);
      ASSERT_TRUE(mdp.check().empty()) << mdp.check();
      ASSERT_EQ(best_survival(mdp), 0.0) << "seed " << seed << " wall " << wall;
      const auto c = certain_collision(mdp);
      ASSERT_TRUE(c.has_value()) << "seed " << seed << " wall " << wall;
      // s_wall^wall is reached along sigma_on (its on-laws lose only some particles).
      EXPECT_EQ(c->last_decision_point_reached, wall) << "seed " << seed;
    }
}

TEST(CertainCollision, CollisionAtTheStartReachesOnlyDecisionPointZero) {
  TriangularMdp mdp(1, 10);
  const StateId s0 = mdp.decision_state(0, 0);
  mdp.state(s0).reached = 10;
  mdp.state(s0).choices.push_back({Action::on, {{mdp.coll(), 10, 1.0}}});
  mdp.state(s0).choices.push_back({Action::off, {{mdp.coll(), 10, 1.0}}});
  for (StateId s : {mdp.decision_state(1, 0), mdp.decision_state(1, 1)})
    mdp.state(s).choices.push_back({Action::end, {{mdp.coll(), 10, 1.0}}});
  for (StateId s : {mdp.coll(), mdp.targ(), mdp.free()}) mdp.state(s).choices.push_back({Action::stay, {{s, 10, 1.0}}});
  const auto c = certain_collision(mdp);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->last_decision_point_reached, 0);
  EXPECT_FALSE(certain_collision(test::tiny_nm_mdp()).has_value());  // general MDPs are not judged
}

}  // namespace
}  // namespace tradeoff
