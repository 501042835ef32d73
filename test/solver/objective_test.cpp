// Objective names, parsing of objective lists and the scenario defaults.
#include "solver/objective.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tradeoff {
namespace {

TEST(Objective, NamesRoundTripAndDirections) {
  for (Objective o : all_objectives()) EXPECT_EQ(objective_from_name(objective_name(o)), o);
  EXPECT_FALSE(objective_from_name("energy").has_value());
  EXPECT_TRUE(is_maximized(Objective::p_targ));
  EXPECT_FALSE(is_maximized(Objective::p_coll));
  ObjectiveValues v;
  v.p_targ = 0.9;
  EXPECT_DOUBLE_EQ(v.cost(Objective::p_targ), -0.9);
}

TEST(Objective, ParsesListsOfTwoToFour) {
  const auto o = parse_objective_list("P_targ, P_coll,E_energy", "cli", "--objectives");
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[2], Objective::e_energy);
  EXPECT_THROW(parse_objective_list("P_targ", "cli", "--objectives"), InputError);
  EXPECT_THROW(parse_objective_list("P_targ,P_targ", "cli", "--objectives"), InputError);
  EXPECT_THROW(parse_objective_list("P_targ,P_coll,E_energy,E_energy_loc,E_duration", "cli", "--objectives"),
               InputError);
  EXPECT_THROW(parse_objective_list("P_targ,Energy", "cli", "--objectives"), InputError);
}

TEST(Objective, ScenarioDefaultsAddDurationForTheHardwareModel) {
  Scenario sc;
  sc.model = RobotModel::unicycle;
  EXPECT_EQ(scenario_objectives(sc).size(), 3u);
  sc.model = RobotModel::linear2d;
  const auto hw = scenario_objectives(sc);
  ASSERT_EQ(hw.size(), 4u);
  EXPECT_EQ(hw[3], Objective::e_duration);
  sc.objectives = {"P_targ", "E_energy"};
  EXPECT_EQ(scenario_objectives(sc).size(), 2u);
  sc.objectives = {"P_targ", "nonsense"};
  EXPECT_THROW(scenario_objectives(sc), InputError);
}

}  // namespace
}  // namespace tradeoff
