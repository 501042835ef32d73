// Whether a schedule's values, evaluated on the MDP, meet a query's constraints, and by how much
// each missed one is missed: a strategy computed elsewhere (PRISM's, read back from a file with 6
// significant digits) can land just outside the bound it was computed for.
#pragma once

#include <string>
#include <vector>

#include "solver/objective.h"
#include "solver/query.h"

namespace tradeoff {

// A bound is missed when the value is beyond it by more than this (times max(1, |bound|)): the
// embedded LP's own schedules evaluate to their bounds within about 1e-15.
inline constexpr double kConstraintMissTolerance = 1e-12;

struct ConstraintMiss {
  Constraint constraint;
  double value = 0.0;
  double shortfall = 0.0;  // how far beyond the bound, > 0
};

std::vector<ConstraintMiss> missed_constraints(const std::vector<Constraint>& constraints,
                                               const ObjectiveValues& values);

// "P_targ = 0.989999987 against P_targ>=0.99: misses it by 1.3e-08"
std::string miss_text(const ConstraintMiss& miss);

}  // namespace tradeoff
