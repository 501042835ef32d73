#include "solver/front_membership.h"

#include <cmath>

namespace tradeoff {

CostPoint normalized_cost(const ParetoFront& front, const ObjectiveValues& values) {
  CostPoint z(front.objectives.size());
  for (std::size_t k = 0; k < z.size(); ++k)
    z[k] = (values.cost(front.objectives[k]) - front.cost_lo[k]) / front.cost_range[k];
  return z;
}

std::vector<CostPoint> normalized_vertices(const ParetoFront& front) {
  std::vector<CostPoint> pts;
  for (const ParetoVertex& v : front.vertices) pts.push_back(normalized_cost(front, v.values));
  return pts;
}

int vertex_index(const ParetoFront& front, const ObjectiveValues& values) {
  const CostPoint y = normalized_cost(front, values);
  for (std::size_t v = 0; v < front.vertices.size(); ++v) {
    const CostPoint z = normalized_cost(front, front.vertices[v].values);
    double dist = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) dist = std::max(dist, std::abs(y[k] - z[k]));
    if (dist <= front.tolerance) return static_cast<int>(v);
  }
  return -1;
}

bool is_pareto_optimal(const ParetoFront& front, const ObjectiveValues& values) {
  const double gain = max_total_improvement(normalized_vertices(front), normalized_cost(front, values));
  return !(gain > front.tolerance * static_cast<double>(front.objectives.size()));
}

bool is_weakly_dominated_by_front(const ParetoFront& front, const ObjectiveValues& values) {
  return in_downward_closure(normalized_vertices(front), normalized_cost(front, values), front.tolerance);
}

}  // namespace tradeoff
