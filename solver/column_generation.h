// Constrained queries by column generation (Dantzig-Wolfe) for MDPs too large for the
// occupation-measure LP: the master LP mixes deterministic schedules (columns), and the
// weighted-sum oracle, with the master's dual prices as weights, prices new ones. Exact like
// the occupation LP (the optimum mixes at most constraints + 1 schedules) and each iteration
// costs one backward pass; solve_query() picks it automatically above a size (query.h).
#pragma once

#include "abstraction/triangular_mdp.h"
#include "solver/query.h"

namespace tradeoff {

QueryResult solve_query_by_columns(const TriangularMdp& mdp, const Query& query);

}  // namespace tradeoff
