// missed_constraints: which bounds a schedule's values miss and by how much (the rounding case of
// a PRISM strategy: 0.989999987 against P_targ >= 0.99), and that values on the bound pass.
#include "solver/constraint_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tradeoff {
namespace {

TEST(ConstraintCheck, ReportsEachMissWithItsShortfall) {
  ObjectiveValues v;
  v.p_targ = 0.989999987;
  v.p_coll = 0.010000013;
  v.energy_j = 6255.5;
  const std::vector<Constraint> c = {{Objective::p_targ, Relation::at_least, 0.99},
                                     {Objective::p_coll, Relation::at_most, 0.01},
                                     {Objective::e_energy, Relation::at_most, 7000.0}};
  const auto misses = missed_constraints(c, v);
  ASSERT_EQ(misses.size(), 2u);
  EXPECT_EQ(misses[0].constraint.objective, Objective::p_targ);
  EXPECT_NEAR(misses[0].shortfall, 1.3e-8, 1e-15);
  EXPECT_EQ(misses[1].constraint.objective, Objective::p_coll);
  EXPECT_NEAR(misses[1].shortfall, 1.3e-8, 1e-15);
  EXPECT_THAT(miss_text(misses[0]), ::testing::HasSubstr("P_targ = 0.989999987 against P_targ>=0.99: misses it by 1.3e-08"));
}

TEST(ConstraintCheck, ValuesOnTheBoundOrWithinFloatingPointNoiseMeetIt) {
  ObjectiveValues v;
  v.p_targ = 0.99 - 1e-15;  // the exact LP's schedule, evaluated
  v.energy_j = 5000.0 + 1e-9;  // 2e-13 of the bound
  EXPECT_TRUE(missed_constraints({{Objective::p_targ, Relation::at_least, 0.99},
                                  {Objective::e_energy, Relation::at_most, 5000.0}},
                                 v)
                  .empty());
  v.energy_j = 5000.0 + 1e-7;  // 2e-11 of the bound: a miss
  EXPECT_EQ(missed_constraints({{Objective::e_energy, Relation::at_most, 5000.0}}, v).size(), 1u);
}

}  // namespace
}  // namespace tradeoff
