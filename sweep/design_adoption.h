// Finished designs that changed id: inserting a value into an axis renumbers the designs after
// it, so a finished directory can hold the design another id now names (same key). Such
// directories are moved to their new ids instead of running the design again.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sweep/design_plan.h"

namespace tradeoff::sweep {

// Moves every finished OUT/designs/<old>/ whose key is that of a planned design without a
// finished directory of its own to OUT/designs/<new>/ (the stale directory there is removed
// first); returns the (old, new) ids moved. Call it with OUT locked and no design running.
// Throws EnvironmentError if a directory cannot be moved.
std::vector<std::pair<std::string, std::string>> adopt_finished_designs(const SweepPlan& plan, const std::string& out_dir);

}  // namespace tradeoff::sweep
