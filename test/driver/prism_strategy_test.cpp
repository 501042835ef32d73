// policy_from_adversary on a real PRISM LP run of the exported tiny scenario (fixtures in
// test/data/prism/prism-4.10.2-dev/tiny-scenario/, with the mdp.json the model was made from).
// PRISM's reachable states skip FREE (unreachable there), so its index 23 is SINK, not FREE:
// only the states file gets this right. The strategy must achieve PRISM's printed value,
// min E_energy s.t. P_targ >= 0.9957, P_coll <= 0.0085 = 1068.779809999956, on our MDP.
#include "driver/prism_strategy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "abstraction/mdp_json.h"
#include "common/input_error.h"
#include "driver/crosscheck.h"
#include "solver/schedule.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

using ::testing::HasSubstr;

std::string scenario_fixture(const std::string& name) {
  return test::prism_fixture("tiny-scenario/" + name);
}

class PrismStrategyTest : public ::testing::Test {
 protected:
  TriangularMdp mdp_ = read_mdp_json(scenario_fixture("mdp.json"));
  std::string adv_path_ = scenario_fixture("lp_min_energy_adversary.tra");
  std::string sta_path_ = scenario_fixture("lp_min_energy_states.sta");
  AdversaryFile adv_ = read_adversary(adv_path_);
  StatesFile states_ = read_states(sta_path_);
};

TEST_F(PrismStrategyTest, MapsThroughTheStatesFile) {
  ASSERT_EQ(mdp_.state_count(), 24u);
  EXPECT_EQ(states_.values.size(), 24u);  // 23 MDP states reachable in PRISM, plus SINK
  EXPECT_EQ(states_.integer(23, "s", sta_path_), 24);  // SINK = mdp.state_count()
  PrismStrategy st = policy_from_adversary(mdp_, adv_, adv_path_, states_, sta_path_);
  // s_0^0 randomizes: off 0.44, on 0.56 (choices in the MDP's order: on, off).
  const MdpState& s00 = mdp_.state(mdp_.decision_state(0, 0));
  for (std::size_t k = 0; k < s00.choices.size(); ++k) {
    double expected = s00.choices[k].action == Action::on ? 0.56 : 0.44;
    EXPECT_NEAR(st.policy.probability(mdp_.decision_state(0, 0), k), expected, 1e-12);
  }
  // Lines exist for 13 MDP states (COLL and TARG via [stay]); the other 11 take their first
  // choice (10 unvisited decision states and FREE).
  EXPECT_EQ(st.states_with_lines, 13u);
  EXPECT_EQ(st.states_filled, 11u);
}

TEST_F(PrismStrategyTest, StrategyAchievesPrismsValueOnOurMdp) {
  PrismStrategy st = policy_from_adversary(mdp_, adv_, adv_path_, states_, sta_path_);
  ObjectiveValues v = evaluate_policy(mdp_, st.policy);
  EXPECT_TRUE(kAdversaryTolerance.accepts(v.energy_j, 1068.779809999956)) << v.energy_j;
  EXPECT_GE(v.p_targ, 0.9957 - 1e-6);
  EXPECT_LE(v.p_coll, 0.0085 + 1e-6);
  // As an (i, j) schedule it evaluates the same.
  Schedule schedule = schedule_from_policy(mdp_, st.policy);
  EXPECT_NEAR(evaluate_schedule(mdp_, schedule).energy_j, v.energy_j, 1e-9);
  EXPECT_DOUBLE_EQ(schedule.probability(0, 0, Action::on), 0.56);
}

TEST_F(PrismStrategyTest, StatesFileOfAnotherRunIsRefused) {
  StatesFile wrong = parse_states("(s)\n0:(0)\n1:(1)\n", "other.sta");
  try {
    policy_from_adversary(mdp_, adv_, adv_path_, wrong, "other.sta");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), adv_path_);
    EXPECT_THAT(e.what(), HasSubstr("other.sta lists 2"));
  }
  StatesFile no_s = parse_states("(x)\n0:(0)\n1:(1)\n", "x.sta");
  AdversaryFile two = parse_adversary("2 ?\n0 1 1 on\n", "a.tra");
  EXPECT_THROW(policy_from_adversary(mdp_, two, "a.tra", no_s, "x.sta"), InputError);
}

TEST_F(PrismStrategyTest, ActionTheStateDoesNotOfferIsRefused) {
  // s_1^0 offers off and sbo, never on.
  StatesFile states = parse_states("(s)\n0:(1)\n1:(3)\n", "s.sta");
  AdversaryFile adv = parse_adversary("2 ?\n0 1 1 on\n", "a.tra");
  try {
    policy_from_adversary(mdp_, adv, "a.tra", states, "s.sta");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("takes action 'on'"));
  }
}

TEST_F(PrismStrategyTest, StateValueOutsideTheMdpIsRefused) {
  StatesFile states = parse_states("(s)\n0:(0)\n1:(99)\n", "s.sta");
  AdversaryFile adv = parse_adversary("2 ?\n1 0 1 on\n", "a.tra");
  EXPECT_THROW(policy_from_adversary(mdp_, adv, "a.tra", states, "s.sta"), InputError);
}

}  // namespace
}  // namespace tradeoff
