// Choosing a schedule by its guarantees (`tradeoff schedule --robust`): the candidate whose
// robust bound of the optimized objective is best among those whose robust bounds meet every
// constraint. Candidates: the Pareto vertices, mixtures of two vertices (weights in twentieths),
// and the robust single-objective optima's schedules (docs/uncertainty.md, "Robust choice").
#pragma once

#include <string>

#include "abstraction/interval_mdp.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/query.h"

namespace tradeoff {

// One constraint at one candidate: its guarantee, its estimate (the MDP's value) and what it
// misses by (0 when the guarantee meets the constraint).
struct ConstraintMiss {
  Constraint constraint;
  double guarantee = 0.0, estimate = 0.0, miss = 0.0;
};

struct RobustChoice {
  bool feasible = false;
  Policy policy;                                       // when feasible
  ObjectiveValues bound = ObjectiveValues::unknown();  // its guarantees
  std::string description;                             // "vertex 3", "0.35 x vertex 2 + 0.65 x vertex 5", ...
  std::size_t candidates = 0;
  // Feasible: the best vertex (deterministic) whose guarantees meet the constraints, 1-based, 0
  // when none does, and its guarantees.
  std::size_t best_vertex = 0;
  ObjectiveValues best_vertex_bound = ObjectiveValues::unknown();
  // Infeasible: the best robust bound each objective reaches on its own (the robust optima).
  ObjectiveValues best_reachable = ObjectiveValues::unknown();
  // Infeasible: the candidate nearest to passing (the fewest particles_to_meet over its
  // constraints; without a candidate whose estimates meet every constraint, the smallest largest
  // miss), every constraint there, and that candidate's particle estimate (+infinity when an
  // estimate itself misses: more particles would not help).
  std::string nearest_description;
  std::vector<ConstraintMiss> nearest_misses;
  double particles_needed = 0.0;
};

// How many particles would let a guarantee meet its constraint, if the estimate stayed where it
// is and the guarantee's distance from it (the width) shrank like 1/sqrt(N), as a confidence
// interval's does: N (width / margin)^2, margin = how far the estimate is on the constraint's
// good side. At most N when the guarantee already meets it; +infinity when the estimate does not.
// An estimate, not a promise (docs/uncertainty.md, "Robust choice").
double particles_to_meet(double particles, double estimate, double guarantee, const Constraint& c);

// A front with more than 40 vertices mixes only vertices next to each other in the front's order.
RobustChoice robust_choice(const TriangularMdp& mdp, const IntervalMdp& imdp, const ParetoFront& front,
                           const Query& query);

}  // namespace tradeoff
