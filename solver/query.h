// Constrained queries over the achievable set (the paper's design questions): "minimize E_energy
// subject to P_targ >= 0.99, P_coll <= 0.01", "maximize P_targ subject to E_energy <= 6000", or
// "is this point achievable". Solved exactly as a linear program over occupation measures
// x(s, a) >= 0 with flow conservation from the initial state (acyclic MDP), with GLPK; the
// answer's randomized schedule is pi(a|s) = x(s,a) / sum_a x(s,a). Infeasibility is a status
// with the closest achievable values, not an exception; bad queries throw InputError.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/policy.h"

namespace tradeoff {

enum class Relation { at_most, at_least };

struct Constraint {
  Objective objective;
  Relation relation;
  double bound;
};

// "P_targ>=0.99,P_coll<=0.01" (also "=>" / "=<"); InputError names `source` and `field`.
std::vector<Constraint> parse_constraints(const std::string& text, const std::string& source,
                                          const std::string& field);
std::string constraint_text(const Constraint& c);  // "P_targ>=0.99"

struct Query {
  std::optional<Objective> optimize;  // none: a feasibility (achievability) question
  bool maximize = false;
  std::vector<Constraint> constraints;
};

// The constraints "at least as good as `point` in each of `objectives`" (>= for P_targ).
Query achievability_query(const std::vector<Objective>& objectives, const ObjectiveValues& point);

enum class QueryStatus { optimal, infeasible };
const char* query_status_name(QueryStatus s);  // "optimal", "infeasible"

struct QueryResult {
  QueryStatus status = QueryStatus::infeasible;
  // optimal: the schedule and its values, evaluated by a forward pass (they equal the LP's
  // up to GLPK's rounding, which `lp_value` lets a caller check).
  Policy policy;
  ObjectiveValues values;
  double lp_value = 0.0;  // the LP's optimum of the optimized objective (0 for feasibility)
  // infeasible: for each constraint, the best its objective reaches over all schedules, and
  // the schedule that violates the constraints least (the smallest uniform relaxation, in
  // units of each objective's range), with its values.
  std::vector<double> best_alone;
  double relaxation = 0.0;
  Policy closest_policy;
  ObjectiveValues closest_values;
  std::string message;  // one line for people
};

// MDPs with more state-action pairs than kOccupationLpMaxChoices (about n = 140 waypoints) are
// solved by column generation instead (solver/column_generation.h): same answer, same result
// type, but GLPK's simplex on the full occupation LP would take minutes there.
constexpr std::size_t kOccupationLpMaxChoices = 20000;
QueryResult solve_query(const TriangularMdp& mdp, const Query& query);
// The occupation-measure LP whatever the size (tests compare both methods).
QueryResult solve_query_by_occupation(const TriangularMdp& mdp, const Query& query);

}  // namespace tradeoff
