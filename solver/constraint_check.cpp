#include "solver/constraint_check.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tradeoff {

std::vector<ConstraintMiss> missed_constraints(const std::vector<Constraint>& constraints,
                                               const ObjectiveValues& values) {
  std::vector<ConstraintMiss> misses;
  for (const Constraint& c : constraints) {
    const double v = values.get(c.objective);
    const double beyond = c.relation == Relation::at_least ? c.bound - v : v - c.bound;
    if (beyond > kConstraintMissTolerance * std::max(1.0, std::abs(c.bound)) || std::isnan(v))
      misses.push_back({c, v, beyond});
  }
  return misses;
}

std::string miss_text(const ConstraintMiss& miss) {
  return fmt::format("{} = {:.12g} against {}: misses it by {:.2g}", objective_name(miss.constraint.objective),
                     miss.value, constraint_text(miss.constraint), miss.shortfall);
}

}  // namespace tradeoff
