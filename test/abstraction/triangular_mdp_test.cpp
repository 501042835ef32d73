#include "abstraction/triangular_mdp.h"

#include <gtest/gtest.h>

#include <set>

namespace tradeoff {
namespace {

TEST(TriangularMdp, HasQuadraticStateCount) {
  for (int n = 1; n <= 60; ++n) {
    TriangularMdp mdp(n, 10);
    EXPECT_EQ(mdp.state_count(), static_cast<std::size_t>((n + 1) * (n + 2) / 2 + 3)) << "n=" << n;
  }
}

TEST(TriangularMdp, IndexesEveryStateOnceInTopologicalOrder) {
  const int n = 7;
  TriangularMdp mdp(n, 1);
  std::set<StateId> seen;
  StateId previous = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j) {
      const StateId s = mdp.decision_state(i, j);
      EXPECT_TRUE(seen.insert(s).second);
      EXPECT_EQ(mdp.state(s).i, i);
      EXPECT_EQ(mdp.state(s).j, j);
      if (i + j > 0) {
        EXPECT_GT(s, previous);
      }
      previous = s;
    }
  EXPECT_EQ(mdp.coll(), seen.size());
  EXPECT_EQ(mdp.state(mdp.targ()).kind, StateKind::targ);
  EXPECT_EQ(mdp.state(mdp.free()).kind, StateKind::free);
  EXPECT_THROW(mdp.decision_state(3, 4), std::out_of_range);
}

TEST(TriangularMdp, AbsorbingStatesLoopOnThemselves) {
  TriangularMdp mdp(2, 5);
  for (StateId s : {mdp.coll(), mdp.targ(), mdp.free()}) {
    ASSERT_EQ(mdp.state(s).choices.size(), 1u);
    const Choice& c = mdp.state(s).choices[0];
    EXPECT_EQ(c.action, Action::stay);
    ASSERT_EQ(c.transitions.size(), 1u);
    EXPECT_EQ(c.transitions[0].target, s);
    EXPECT_EQ(c.transitions[0].count, 5u);
  }
}

TEST(TriangularMdp, CheckReportsCountsThatDoNotSumToN) {
  TriangularMdp mdp(1, 4);
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; j <= i; ++j)
      mdp.state(mdp.decision_state(i, j)).choices.push_back(
          Choice{Action::end, {Transition{mdp.targ(), 4, 1.0}}});
  EXPECT_EQ(mdp.check(), "");
  mdp.state(0).choices[0].transitions[0].count = 3;
  EXPECT_NE(mdp.check().find("sum to 3"), std::string::npos);
}

// With K modules row i holds s_i^0 and K states per j >= 1: |S| = (n+1) + K n(n+1)/2 + 3
// (docs/semantics.md), which is the one-module triangle for K = 1.
TEST(TriangularMdp, ModularStateCountFollowsTheSizeFormula) {
  for (int k = 1; k <= 4; ++k)
    for (int n = 1; n <= 30; ++n) {
      std::vector<std::string> names;
      for (int m = 0; m < k && k > 1; ++m) names.push_back("m" + std::to_string(m));
      TriangularMdp mdp(n, 10, names);
      EXPECT_EQ(mdp.modules(), k);
      EXPECT_EQ(mdp.state_count(), static_cast<std::size_t>((n + 1) + k * n * (n + 1) / 2 + 3))
          << "n=" << n << " K=" << k;
    }
}

TEST(TriangularMdp, IndexesEveryModularStateOnceInTopologicalOrder) {
  const int n = 6;
  TriangularMdp mdp(n, 1, {"gnss", "lidar", "uwb"});
  std::set<StateId> seen;
  StateId previous = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : 3); ++m) {
        const StateId s = mdp.decision_state(i, j, m);
        EXPECT_TRUE(seen.insert(s).second);
        EXPECT_EQ(mdp.state(s).i, i);
        EXPECT_EQ(mdp.state(s).j, j);
        EXPECT_EQ(mdp.state(s).m, m);
        if (s > 0) {
          EXPECT_EQ(s, previous + 1);  // row by row, j by j, module by module
        }
        previous = s;
      }
  EXPECT_EQ(mdp.coll(), seen.size());
  EXPECT_THROW(mdp.decision_state(2, 0, 1), std::out_of_range);  // s_i^0 has no module
  EXPECT_THROW(mdp.decision_state(2, 1, 3), std::out_of_range);
  EXPECT_EQ(mdp.state_label(mdp.decision_state(4, 2, 1)), "s_4^2,lidar");
  EXPECT_EQ(mdp.state_label(mdp.decision_state(4, 0)), "s_4^0");
}

TEST(TriangularMdp, ActionLabelsNameTheModuleOnlyWithSeveralModules) {
  TriangularMdp one(2, 1);
  Choice on{Action::on, {}};
  EXPECT_EQ(one.action_label(on), "on");
  EXPECT_EQ(one.parse_action_label("sbo"), (std::pair{Action::sbo, 0}));
  EXPECT_FALSE(one.parse_action_label("on:lidar").has_value());

  TriangularMdp two(2, 1, {"gnss", "lidar"});
  on.module = 1;
  EXPECT_EQ(two.action_label(on), "on:lidar");
  Choice off{Action::off, {}};
  EXPECT_EQ(two.action_label(off), "off");
  for (const char* label : {"on:gnss", "on:lidar", "sbo:gnss", "sbo:lidar", "off", "end", "stay"}) {
    const auto parsed = two.parse_action_label(label);
    ASSERT_TRUE(parsed.has_value()) << label;
    Choice c{parsed->first, {}};
    c.module = parsed->second;
    EXPECT_EQ(two.action_label(c), label);
  }
  for (const char* label : {"on", "sbo", "off:gnss", "on:uwb", "on:", "boot:gnss"})
    EXPECT_FALSE(two.parse_action_label(label).has_value()) << label;
  EXPECT_THROW(TriangularMdp(2, 1, {"gnss", "2d-lidar"}), std::invalid_argument);
}

TEST(Action, NamesRoundTrip) {
  for (Action a : {Action::on, Action::off, Action::sbo, Action::end, Action::stay})
    EXPECT_EQ(action_from_name(action_name(a)), a);
  EXPECT_FALSE(action_from_name("boot").has_value());
}

}  // namespace
}  // namespace tradeoff
