// Constrained queries over occupation measures: the tiny PRISM model's known answer, agreement
// with an independent LP over the front's vertices, infeasibility reporting, achievability, and
// the query's schedule evaluating back to the LP's value.
#include "solver/query.h"
#include "solver/column_generation.h"

#include <glpk.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "solver/front_membership.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

// The same query over convex combinations of the front's vertices (an independent LP).
double front_lp_optimum(const ParetoFront& f, const Query& q) {
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  const int n = static_cast<int>(f.vertices.size());
  const int rows = static_cast<int>(q.constraints.size()) + 1;
  glp_add_rows(lp, rows);
  glp_add_cols(lp, n);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int r = 0; r < rows; ++r) {
    if (r + 1 < rows) {
      const Constraint& c = q.constraints[r];
      if (c.relation == Relation::at_most)
        glp_set_row_bnds(lp, r + 1, GLP_UP, 0, c.bound);
      else
        glp_set_row_bnds(lp, r + 1, GLP_LO, c.bound, 0);
    } else {
      glp_set_row_bnds(lp, r + 1, GLP_FX, 1, 1);
    }
    for (int v = 0; v < n; ++v) {
      ia.push_back(r + 1);
      ja.push_back(v + 1);
      ar.push_back(r + 1 < rows ? f.vertices[v].values.get(q.constraints[r].objective) : 1.0);
    }
  }
  for (int v = 0; v < n; ++v) {
    glp_set_col_bnds(lp, v + 1, GLP_LO, 0, 0);
    glp_set_obj_coef(lp, v + 1, f.vertices[v].values.get(*q.optimize));
  }
  glp_set_obj_dir(lp, q.maximize ? GLP_MAX : GLP_MIN);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.presolve = GLP_ON;
  glp_simplex(lp, &parm);
  const double value = glp_get_status(lp) == GLP_OPT ? glp_get_obj_val(lp) : NAN;
  glp_delete_prob(lp);
  return value;
}

TEST(Query, TinyModelMatchesPrismMultiObjectiveResult) {
  // multi(R{"energy"}min=? [C], P>=0.9 [F "targ"], P<=0.05 [F "coll"]) = 3.5077255871446...
  const TriangularMdp mdp = test::tiny_nm_mdp();
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = parse_constraints("P_targ>=0.9, P_coll<=0.05", "test", "constraints");
  const QueryResult r = solve_query(mdp, q);
  ASSERT_EQ(r.status, QueryStatus::optimal);
  EXPECT_NEAR(r.lp_value, 3.5077255871446, 1e-12);
  EXPECT_NEAR(r.values.energy_j, r.lp_value, 1e-9);
  EXPECT_GE(r.values.p_targ, 0.9 - 1e-9);
  EXPECT_LE(r.values.p_coll, 0.05 + 1e-9);
  EXPECT_NEAR(evaluate_policy(mdp, r.policy).energy_j, 3.5077255871446, 1e-9);
  // The optimum lies on the front and equals the LP over the front's vertices.
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  EXPECT_TRUE(is_pareto_optimal(f, r.values));
  EXPECT_NEAR(front_lp_optimum(f, q), r.lp_value, 1e-9);
}

TEST(Query, MaximizeProbabilityWithinABudget) {
  const TriangularMdp mdp = test::tiny_nm_mdp();
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  q.constraints = parse_constraints("E_energy<=3,P_coll<=0.05", "test", "constraints");
  const QueryResult r = solve_query(mdp, q);
  ASSERT_EQ(r.status, QueryStatus::optimal);
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  EXPECT_NEAR(r.lp_value, front_lp_optimum(f, q), 1e-9);
  EXPECT_NEAR(r.values.p_targ, r.lp_value, 1e-9);
  EXPECT_LE(r.values.energy_j, 3.0 + 1e-9);
}

TEST(Query, InfeasibleGivesStatusAndClosestValues) {
  const TriangularMdp mdp = test::tiny_nm_mdp();
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = parse_constraints("P_targ>=0.99,P_coll<=0.01", "test", "constraints");
  const QueryResult r = solve_query(mdp, q);
  ASSERT_EQ(r.status, QueryStatus::infeasible);
  ASSERT_EQ(r.best_alone.size(), 2u);
  EXPECT_NEAR(r.best_alone[0], 0.98, 1e-12);  // max P_targ: safe + push
  EXPECT_NEAR(r.best_alone[1], 0.0, 1e-12);   // min P_coll: safe + wait
  EXPECT_GT(r.relaxation, 0.0);
  EXPECT_NE(r.message.find("infeasible"), std::string::npos);
  // The closest schedule violates each constraint by at most the relaxation (range units).
  EXPECT_LE(0.99 - r.closest_values.p_targ, r.relaxation * (0.98 - 0.8) + 1e-9);
}

// s0 has four ways to go: two reach the target with 0.9 and collide with 0.1, one for 8 J and one
// for 5 J; one reaches it with 0.9 for 5 J and collides with 0.05 only; one is cheap and poor.
// P_targ >= 0.97 cannot be met; the closest point is P_targ 0.9, and of those, by hand, the
// 5 J ones, and of those the one colliding least.
TriangularMdp same_probabilities_different_costs() {
  test::GeneralMdpBuilder b;
  b.add_state();
  const StateId coll = b.add_state(StateKind::coll);
  const StateId targ = b.add_state(StateKind::targ);
  const StateId free = b.add_state(StateKind::free);
  const StateId sink = b.add_state();
  b.add_choice(0, Action::on, {{targ, 0.9}, {coll, 0.1}}, 8.0, 0, 1);
  b.add_choice(0, Action::off, {{targ, 0.9}, {coll, 0.1}}, 5.0, 0, 1);
  b.add_choice(0, Action::sbo, {{targ, 0.9}, {coll, 0.05}, {free, 0.05}}, 5.0, 0, 1);
  b.add_choice(0, Action::end, {{targ, 0.5}, {free, 0.5}}, 1.0, 0, 1);
  for (StateId s : {coll, targ, free}) b.add_choice(s, Action::end, {{sink, 1.0}});
  b.add_choice(sink, Action::stay, {{sink, 1.0}});
  return b.build(0);
}

TEST(Query, InfeasibleClosestPointIsTheCheapestAndNotDominated) {
  const TriangularMdp mdp = same_probabilities_different_costs();
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = parse_constraints("P_targ>=0.97", "test", "constraints");
  const QueryResult r = solve_query(mdp, q);
  ASSERT_EQ(r.status, QueryStatus::infeasible);
  EXPECT_NEAR(r.closest_values.p_targ, 0.9, 1e-9);
  EXPECT_NEAR(r.closest_values.energy_j, 5.0, 1e-8);  // never the 8 J way
  ASSERT_EQ(r.relaxed.size(), 1u);
  // Relaxed by the least t in units of P_targ's range over all schedules (0.5 .. 0.9).
  EXPECT_NEAR(r.relaxed[0].bound, 0.97 - r.relaxation * 0.4, 1e-8);
  EXPECT_NEAR(r.relaxed[0].bound, 0.9, 1e-8);
  // Asked to be non-dominated in P_coll too: the 5 J way that collides with 0.05.
  q.closest_not_dominated_in = kThree;
  const QueryResult n = solve_query(mdp, q);
  ASSERT_EQ(n.status, QueryStatus::infeasible);
  EXPECT_NEAR(n.closest_values.p_targ, 0.9, 1e-9);
  EXPECT_NEAR(n.closest_values.energy_j, 5.0, 1e-8);
  EXPECT_NEAR(n.closest_values.p_coll, 0.05, 1e-9);
  EXPECT_NEAR(n.closest_policy.probability(0, 2), 1.0, 1e-9);
}

TEST(Query, AchievabilityOfPoints) {
  const TriangularMdp mdp = test::tiny_nm_mdp();
  ObjectiveValues p;
  p.p_targ = 0.891;
  p.p_coll = 0.1;
  p.energy_j = 2.35;
  EXPECT_EQ(solve_query(mdp, achievability_query(kThree, p)).status, QueryStatus::optimal);
  p.energy_j = 2.0;  // cheaper than the front allows at that P_targ / P_coll
  EXPECT_EQ(solve_query(mdp, achievability_query(kThree, p)).status, QueryStatus::infeasible);
}

TEST(Query, RandomTriangularMdpsAgreeWithTheFront) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 12;
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    const ParetoFront f = compute_pareto_front(mdp, kThree);
    // A P_targ bound halfway between the extremes is always feasible.
    double lo = 1, hi = 0;
    for (const auto& v : f.vertices) {
      lo = std::min(lo, v.values.p_targ);
      hi = std::max(hi, v.values.p_targ);
    }
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, 0.5 * (lo + hi)}};
    const QueryResult r = solve_query(mdp, q);
    ASSERT_EQ(r.status, QueryStatus::optimal);
    EXPECT_NEAR(r.values.energy_j, r.lp_value, 1e-9 * std::max(1.0, r.lp_value));
    EXPECT_NEAR(front_lp_optimum(f, q), r.lp_value, 1e-8 * std::max(1.0, r.lp_value));
    EXPECT_TRUE(is_weakly_dominated_by_front(f, r.values));
  }
}

TEST(Query, ParsesAndRejectsConstraintText) {
  const auto c = parse_constraints("P_targ>=0.99, E_energy<=6000", "cli", "--subject-to");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].objective, Objective::p_targ);
  EXPECT_EQ(c[0].relation, Relation::at_least);
  EXPECT_DOUBLE_EQ(c[1].bound, 6000);
  EXPECT_THROW(parse_constraints("P_targ>0.9", "cli", "--subject-to"), InputError);
  EXPECT_THROW(parse_constraints("P_tar>=0.9", "cli", "--subject-to"), InputError);
  EXPECT_THROW(parse_constraints("P_targ>=x", "cli", "--subject-to"), InputError);
  EXPECT_THROW(parse_constraints("", "cli", "--subject-to"), InputError);
}

}  // namespace
}  // namespace tradeoff

namespace tradeoff {
namespace {

TEST(QueryByColumns, AgreesWithTheOccupationLp) {
  const std::vector<std::string> queries = {"P_targ>=0.6", "P_targ>=0.5,P_coll<=0.3", "E_energy<=2000,P_coll<=0.4"};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 12;
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    for (const std::string& text : queries) {
      SCOPED_TRACE(text);
      Query q;
      q.constraints = parse_constraints(text, "test", "constraints");
      q.optimize = text[0] == 'E' ? Objective::p_targ : Objective::e_energy;
      q.maximize = text[0] == 'E';
      const QueryResult a = solve_query_by_occupation(mdp, q);
      const QueryResult b = solve_query_by_columns(mdp, q);
      ASSERT_EQ(a.status, b.status);
      if (a.status == QueryStatus::optimal) {
        const double scale = std::max(1.0, std::abs(a.lp_value));
        EXPECT_NEAR(a.lp_value, b.lp_value, 1e-9 * scale);
        EXPECT_NEAR(b.values.get(*q.optimize), b.lp_value, 1e-9 * scale);
      } else {
        EXPECT_NEAR(a.relaxation, b.relaxation, 1e-9);
      }
    }
  }
  // The tiny model's known answer and its infeasible query.
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = parse_constraints("P_targ>=0.9,P_coll<=0.05", "test", "constraints");
  EXPECT_NEAR(solve_query_by_columns(test::tiny_nm_mdp(), q).lp_value, 3.5077255871446, 1e-12);
  q.constraints = parse_constraints("P_targ>=0.99,P_coll<=0.01", "test", "constraints");
  EXPECT_EQ(solve_query_by_columns(test::tiny_nm_mdp(), q).status, QueryStatus::infeasible);
}

}  // namespace
}  // namespace tradeoff
