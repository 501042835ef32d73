// pareto.csv / pareto.json for a front computed by PRISM-games (`tradeoff pareto --solver
// prism-games`): the embedded solver's pareto.csv format exactly (docs/solver.md), and a
// pareto.json marked with the solver, its version, -paretoepsilon and the run's log, holding the
// vertices' values only (PRISM-games exports no strategies). Vertices are sorted like the
// embedded solver's (by the objectives in order, best first), so files are deterministic.
#pragma once

#include <iosfwd>
#include <string>

#include "driver/prism_solver.h"

namespace tradeoff {

// Sorts result.vertices in place (best first by the objectives in order), and the rays.
void sort_vertices(PrismParetoResult& result);

void write_prism_pareto_csv(const PrismParetoResult& result, std::ostream& out);
void write_prism_pareto_json(const PrismParetoResult& result, std::ostream& out);

// A table for people: vertex number and each objective (6 decimals for probabilities, 3 for
// energies and durations, as the embedded table), with the solver in the heading.
std::string prism_pareto_table(const PrismParetoResult& result);

}  // namespace tradeoff
