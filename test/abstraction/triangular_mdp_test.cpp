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

TEST(Action, NamesRoundTrip) {
  for (Action a : {Action::on, Action::off, Action::sbo, Action::end, Action::stay})
    EXPECT_EQ(action_from_name(action_name(a)), a);
  EXPECT_FALSE(action_from_name("boot").has_value());
}

}  // namespace
}  // namespace tradeoff
