// Adversary (-exportadv) and states (.sta) files from real PRISM runs on the tiny model.
// Expected strategy of the reward-only query 5 (min energy s.t. P_targ >= 0.9, P_coll <= 0.05),
// from the file's weights: state 0 safe 0.567367, fast 0.38937 + 0.0432633; state 2 wait
// 0.325054 + 0.0812636, push 0.0118736 + 0.581808; every other state deterministic.
#include "driver/prism_explicit_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

using test::prism_fixture;
using ::testing::HasSubstr;

TEST(PrismAdversary, ReadsLpAdversaryWithActions) {
  AdversaryFile adv = read_adversary(prism_fixture("adv_p5_lp.tra"));
  EXPECT_EQ(adv.state_count, 7u);
  ASSERT_EQ(adv.transitions.size(), 12u);
  EXPECT_EQ(adv.transitions[0].source, 0u);
  EXPECT_EQ(adv.transitions[0].target, 2u);
  EXPECT_DOUBLE_EQ(adv.transitions[0].probability, 0.567367);
  EXPECT_EQ(adv.transitions[0].action, "safe");
  EXPECT_EQ(adv.transitions[0].line, 2);
}

TEST(PrismAdversary, ActionDistributionsNormalizePerState) {
  auto path = prism_fixture("adv_p5_lp.tra");
  auto dist = action_distributions(read_adversary(path), path);
  // State 6 (the sink) has zero weight and no lines.
  EXPECT_EQ(dist.size(), 6u);
  EXPECT_EQ(dist.count(6), 0u);
  const double fast = 0.38937 + 0.0432633, safe = 0.567367;
  EXPECT_NEAR(dist[0]["safe"], safe / (safe + fast), 1e-12);
  EXPECT_NEAR(dist[0]["fast"], fast / (safe + fast), 1e-12);
  const double wait = 0.325054 + 0.0812636, push = 0.0118736 + 0.581808;
  EXPECT_NEAR(dist[2]["wait"], wait / (wait + push), 1e-12);
  EXPECT_NEAR(dist[2]["push"], push / (wait + push), 1e-12);
  EXPECT_DOUBLE_EQ(dist[1]["careful"], 1.0);
  EXPECT_EQ(dist[1].count("dash"), 0u);
  EXPECT_DOUBLE_EQ(dist[3]["stop"], 1.0);
}

// PRISM's LP export sometimes writes a state's unnormalized occupation measure (weights far above
// 1) instead of probabilities: read as weights, normalized per state.
TEST(PrismAdversary, UnnormalizedWeightsOfAStateAreItsDistribution) {
  const AdversaryFile adv = parse_adversary("3 ?\n0 1 35023.9 off\n0 2 671.066 off\n1 2 0.25 on\n1 2 0.75 off\n", "f");
  auto dist = action_distributions(adv, "f");
  EXPECT_DOUBLE_EQ(dist[0]["off"], 1.0);
  EXPECT_DOUBLE_EQ(dist[1]["on"], 0.25);
  EXPECT_DOUBLE_EQ(dist[1]["off"], 0.75);
  EXPECT_NEAR(adv.transitions[0].probability / (35023.9 + 671.066), 0.98120, 1e-5);
}

TEST(PrismAdversary, ValueIterationExportHasNoActions) {
  auto path = prism_fixture("adv_p5_vi.tra");
  AdversaryFile adv = read_adversary(path);
  EXPECT_EQ(adv.state_count, 7u);
  EXPECT_TRUE(adv.transitions[0].action.empty());
  try {
    action_distributions(adv, path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("-lp"));
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(PrismAdversary, ProductStatesOfProbabilityObjectives) {
  // With P objectives PRISM exports product states: 9 of them, the initial one is 2.
  AdversaryFile adv = read_adversary(prism_fixture("adv_p1_lp.tra"));
  EXPECT_EQ(adv.state_count, 9u);
  EXPECT_EQ(adv.transitions.back().action, "_ec");
}

TEST(PrismAdversary, MalformedFilesNameTheLine) {
  EXPECT_THROW(parse_adversary("", "f"), InputError);
  EXPECT_THROW(parse_adversary("7\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 1 -0.5 a\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 1 nan a\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 1 inf a\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 1 -0.1 a\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 x 0.5 a\n", "f"), InputError);
  EXPECT_THROW(parse_adversary("2 ?\n0 1\n", "f"), InputError);
  try {
    parse_adversary("2 ?\n0 1 1 a\n\n1 2 1 a\n", "adv.tra");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "adv.tra");
    EXPECT_EQ(e.line(), 4);
    EXPECT_THAT(e.what(), HasSubstr("out of range"));
  }
}

TEST(PrismStates, ReadsStatesFile) {
  auto path = prism_fixture("tiny.sta");
  StatesFile states = read_states(path);
  ASSERT_EQ(states.variables, std::vector<std::string>{"s"});
  ASSERT_EQ(states.values.size(), 7u);
  EXPECT_EQ(states.integer(4, "s", path), 4);
  EXPECT_THROW(states.integer(0, "i", path), InputError);
  EXPECT_THROW(states.integer(7, "s", path), InputError);
}

TEST(PrismStates, SeveralVariablesAndBooleans) {
  StatesFile states = parse_states("(i,j,done)\n0:(0,0,false)\n1:(1,-1,true)\n", "f");
  EXPECT_EQ(states.variables.size(), 3u);
  EXPECT_EQ(states.integer(1, "j", "f"), -1);
  EXPECT_EQ(states.values[1][2], "true");
  EXPECT_THROW(states.integer(1, "done", "f"), InputError);
}

TEST(PrismStates, MalformedFilesAreRejected) {
  EXPECT_THROW(parse_states("", "f"), InputError);
  EXPECT_THROW(parse_states("s\n0:(0)\n", "f"), InputError);
  EXPECT_THROW(parse_states("(s)\n1:(0)\n", "f"), InputError);      // index gap
  EXPECT_THROW(parse_states("(s)\n0:(0,1)\n", "f"), InputError);    // arity
  EXPECT_THROW(parse_states("(s)\n0 (0)\n", "f"), InputError);
  try {
    parse_states("(s)\n0:(0)\n1:0\n", "model.sta");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace tradeoff
