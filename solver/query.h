// Constrained queries over the achievable set (the paper's design questions): "minimize E_energy
// subject to P_targ >= 0.99, P_coll <= 0.01", "maximize P_targ subject to E_energy <= 6000", or
// "is this point achievable". Solved exactly as a linear program over occupation measures
// x(s, a) >= 0 with flow conservation from the initial state (acyclic MDP), with GLPK; the
// answer's randomized schedule is pi(a|s) = x(s,a) / sum_a x(s,a). Infeasibility is a status
// with the closest achievable point that no achievable point dominates, not an exception; bad
// queries throw InputError.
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
// Each constraint moved by (relaxation + 1e-9) x scale[k] towards being easier (both methods).
std::vector<Constraint> relaxed_constraints(const std::vector<Constraint>& constraints, double relaxation,
                                            const std::vector<double>& scale);

struct Query {
  std::optional<Objective> optimize;  // none: a feasibility (achievability) question
  bool maximize = false;
  std::vector<Constraint> constraints;
  // When the constraints cannot be met: further objectives (e.g. the front's) in which no
  // achievable point may dominate the closest point, beside the optimized and constrained ones.
  std::vector<Objective> closest_not_dominated_in;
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
  // the closest schedule: the smallest uniform relaxation t of the constraints (in units of each
  // objective's range over all schedules), `relaxed` the constraints moved by t, and among the
  // schedules meeting those, lexicographically the best optimized objective, then the best of
  // each constrained objective in turn, then of each of `closest_not_dominated_in`. So no
  // achievable point is at least as good in all of those objectives and better in one (up to
  // GLPK's tolerance, about 1e-7 of each objective's range; each step keeps 1e-9 of slack).
  std::vector<double> best_alone;
  double relaxation = 0.0;
  std::vector<Constraint> relaxed;
  Policy closest_policy;
  ObjectiveValues closest_values;
  std::string message;  // one line for people
};

// MDPs with more state-action pairs than kOccupationLpMaxChoices (about n = 140 waypoints) are
// solved by column generation instead (solver/column_generation.h): same answer, same result
// type, but GLPK's simplex on the full occupation LP would take minutes there.
constexpr std::size_t kOccupationLpMaxChoices = 20000;
QueryResult solve_query(const TriangularMdp& mdp, const Query& query);
// The occupation-measure LP whatever the size (tests compare both methods). An infeasible
// answer's closest schedule from these two is the least relaxation's only, not yet settled on a
// non-dominated point; solve_query settles it.
QueryResult solve_query_by_occupation(const TriangularMdp& mdp, const Query& query);

}  // namespace tradeoff
