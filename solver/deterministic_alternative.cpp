#include "solver/deterministic_alternative.h"

#include <algorithm>
#include <cmath>

namespace tradeoff {
namespace {

// How far `v` falls short of `c`, 0 when it meets it (1e-9 relative slack for rounding).
double shortfall(const ObjectiveValues& v, const Constraint& c) {
  const double x = v.get(c.objective);
  const double miss = c.relation == Relation::at_least ? c.bound - x : x - c.bound;
  return miss > 1e-9 * std::max(1.0, std::abs(c.bound)) ? miss : 0.0;
}

}  // namespace

std::optional<DeterministicAlternative> nearest_deterministic_vertex(const ParetoFront& front, const Query& query) {
  if (front.vertices.empty()) return std::nullopt;
  // Each constrained objective's range over the vertices, to compare shortfalls across units.
  std::vector<double> range;
  for (const Constraint& c : query.constraints) {
    double lo = INFINITY, hi = -INFINITY;
    for (const ParetoVertex& v : front.vertices) {
      lo = std::min(lo, v.values.get(c.objective));
      hi = std::max(hi, v.values.get(c.objective));
    }
    range.push_back(hi - lo > 0.0 ? hi - lo : std::max(1.0, std::abs(lo)));
  }
  std::optional<DeterministicAlternative> meeting, missing;
  for (std::size_t k = 0; k < front.vertices.size(); ++k) {
    const ObjectiveValues& v = front.vertices[k].values;
    double worst = 0.0;
    for (std::size_t c = 0; c < query.constraints.size(); ++c)
      worst = std::max(worst, shortfall(v, query.constraints[c]) / range[c]);
    if (worst == 0.0) {
      const bool better =
          !meeting || (query.optimize && (query.maximize ? v.get(*query.optimize) >
                                                               front.vertices[meeting->vertex - 1].values.get(*query.optimize)
                                                         : v.get(*query.optimize) <
                                                               front.vertices[meeting->vertex - 1].values.get(*query.optimize)));
      if (better) meeting = DeterministicAlternative{k + 1, true, 0.0};
    } else if (!missing || worst < missing->shortfall) {
      missing = DeterministicAlternative{k + 1, false, worst};
    }
  }
  return meeting ? meeting : missing;
}

}  // namespace tradeoff
