// The figures of a sweep (gnuplot, SVG and PNG): the minimum energy meeting the requirements
// against each axis, one line per combination of the other axes, and the Pareto fronts of the
// cheapest designs overlaid (their E_energy against P_targ trade-off). Data and scripts stay beside them.
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_summary.h"

namespace tradeoff::sweep {

struct SweepFigures {
  std::vector<std::string> files;  // relative to OUT, e.g. figures/energy_by_boot_time_s.svg
  std::vector<std::string> notes;  // skipped or failed figures, for the user
};

// Writes into `dir` (OUT/figures or its staging copy); `design_dir(id)` gives a finished
// design's directory (for its pareto.json).
SweepFigures make_sweep_figures(const SweepSummary& s, const std::string& dir, const std::string& out_dir,
                                std::size_t max_memory_bytes);

}  // namespace tradeoff::sweep
