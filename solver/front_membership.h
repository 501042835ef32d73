// Questions about a computed ParetoFront, answered with small LPs over its vertices in the
// front's normalized cost space: where a point lies (a vertex? Pareto optimal? inside the
// achievable set's downward closure?). Used for sigma_on / sigma_off and by the tests.
#pragma once

#include "solver/front_lp.h"
#include "solver/objective.h"
#include "solver/pareto_front.h"

namespace tradeoff {

// The point's costs in the front's normalization (cost_k - lo_k) / range_k.
CostPoint normalized_cost(const ParetoFront& front, const ObjectiveValues& values);
std::vector<CostPoint> normalized_vertices(const ParetoFront& front);

// Index of the vertex equal to `values` within the front's tolerance (max norm), else -1.
int vertex_index(const ParetoFront& front, const ObjectiveValues& values);
// No achievable point is at least as good in every objective and better in one (by more than
// the tolerance, summed over the objectives).
bool is_pareto_optimal(const ParetoFront& front, const ObjectiveValues& values);
// Some achievable point is at least as good in every objective (within the tolerance).
bool is_weakly_dominated_by_front(const ParetoFront& front, const ObjectiveValues& values);

}  // namespace tradeoff
