// The property texts given to PRISM: the exact strings the real programs accepted on the tiny
// model (see the Command line: banners of the fixtures), built from our objectives and queries.
#include "driver/prism_properties.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "driver/prism_solver.h"

namespace tradeoff {
namespace {

TEST(PrismProperties, GamesParetoPropertyInObjectiveOrder) {
  EXPECT_EQ(games_pareto_property({Objective::e_energy, Objective::p_targ, Objective::p_coll}),
            "<<robot>> (R{\"energy\"}<=0 [ C ] & R{\"targ_r\"}>=0 [ C ] & R{\"coll_r\"}<=0 [ C ])");
  EXPECT_EQ(games_pareto_property({Objective::p_targ, Objective::e_duration,
                                   Objective::e_energy_loc}, "p1"),
            "<<p1>> (R{\"targ_r\"}>=0 [ C ] & R{\"duration\"}<=0 [ C ] & R{\"energy_loc\"}<=0 [ C ])");
}

TEST(PrismProperties, ConstrainedQuery) {
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, 0.9957},
                   {Objective::p_coll, Relation::at_most, 0.0085}};
  EXPECT_EQ(multi_query_property(q),
            "multi(R{\"energy\"}min=? [ C ], R{\"targ_r\"}>=0.9957 [ C ], R{\"coll_r\"}<=0.0085 [ C ])");
  EXPECT_EQ(query_run_name("lp", q), "lp-min-E_energy-P_targ_ge_0.9957-P_coll_le_0.0085");
}

TEST(PrismProperties, MaximizeAndFeasibility) {
  Query max;
  max.optimize = Objective::p_targ;
  max.maximize = true;
  max.constraints = {{Objective::e_energy, Relation::at_most, 6000}};
  EXPECT_EQ(multi_query_property(max),
            "multi(R{\"targ_r\"}max=? [ C ], R{\"energy\"}<=6000 [ C ])");
  Query feasible;
  feasible.constraints = {{Objective::p_coll, Relation::at_most, 1e-5}};
  EXPECT_EQ(multi_query_property(feasible), "multi(R{\"coll_r\"}<=1e-05 [ C ])");
  EXPECT_EQ(query_run_name("vi", feasible), "vi-feasible-P_coll_le_1e-05");
  EXPECT_THROW(multi_query_property(Query{}), InputError);
}

TEST(PrismProperties, PointQueryConstrainsTheOtherObjectivesAtThePoint) {
  ObjectiveValues v;
  v.p_targ = 0.9915;
  v.p_coll = 0.0;
  v.energy_j = 1009.9936875;
  Query q = point_query({Objective::p_targ, Objective::p_coll, Objective::e_energy}, v,
                        Objective::e_energy);
  ASSERT_TRUE(q.optimize.has_value());
  EXPECT_EQ(*q.optimize, Objective::e_energy);
  EXPECT_FALSE(q.maximize);
  ASSERT_EQ(q.constraints.size(), 2u);
  EXPECT_EQ(q.constraints[0].relation, Relation::at_least);
  EXPECT_DOUBLE_EQ(q.constraints[0].bound, 0.9915 - 1e-9);
  EXPECT_EQ(q.constraints[1].relation, Relation::at_most);
  EXPECT_DOUBLE_EQ(q.constraints[1].bound, 1e-9);
  Query t = point_query({Objective::p_targ, Objective::e_energy}, v, Objective::p_targ);
  EXPECT_TRUE(t.maximize);
  EXPECT_DOUBLE_EQ(t.constraints[0].bound, 1009.9936875 * (1 + 1e-9));
}

TEST(PrismProperties, ParetoCurve) {
  EXPECT_EQ(pareto_curve_property(Objective::e_energy, Objective::p_targ),
            "multi(R{\"energy\"}min=? [ C ], R{\"targ_r\"}max=? [ C ])");
}

}  // namespace
}  // namespace tradeoff
