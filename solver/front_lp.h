// Small linear programs over a finite set of points in cost space (every objective minimized),
// solved with GLPK: is a point weakly dominated by a convex combination of the set (the
// downward-closure test), and by how much can it be improved. Used to clean up the vertex
// set, to decide whether sigma_on / sigma_off are Pareto optimal, and by the tests.
#pragma once

#include <vector>

namespace tradeoff {

using CostPoint = std::vector<double>;

// True if some convex combination c of `points` has c_k <= y_k + tolerance for every k.
bool in_downward_closure(const std::vector<CostPoint>& points, const CostPoint& y, double tolerance);

// max over convex combinations c with c <= y (componentwise) of sum_k (y_k - c_k); negative
// infinity if no combination satisfies c <= y. A point of the front gives 0.
double max_total_improvement(const std::vector<CostPoint>& points, const CostPoint& y);

}  // namespace tradeoff
