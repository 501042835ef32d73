// When a chosen schedule is randomized (it draws its action at some decision points), the nearest
// deterministic one the front offers: the Pareto vertex that meets every constraint of the query
// and loses the least of its optimized objective (docs/solver.md, "Randomized schedules").
#pragma once

#include <cstddef>
#include <optional>

#include "solver/pareto_front.h"
#include "solver/query.h"

namespace tradeoff {

struct DeterministicAlternative {
  std::size_t vertex = 0;  // 1-based, as `tradeoff schedule --vertex K` numbers them
  // False: no vertex meets every constraint (only a randomized schedule does); `vertex` is then
  // the one whose largest shortfall is smallest, each shortfall in units of its objective's
  // range over the front's vertices, and `shortfall` that largest one.
  bool meets_constraints = true;
  double shortfall = 0.0;
};

// Among the vertices meeting every constraint (within 1e-9 relative): the best in the optimized
// objective, or without one the first in the front's order; ties go to the earlier vertex.
// Nothing for a front without vertices.
std::optional<DeterministicAlternative> nearest_deterministic_vertex(const ParetoFront& front, const Query& query);

}  // namespace tradeoff
