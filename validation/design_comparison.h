// Comparing two designs of the same mission (the paper's hardware IPC vs IPC2): for each bound
// on the expected duration, the best P_targ, the best P_coll and the energy of the best-P_targ
// schedule each design achieves (exact LPs over occupation measures, solver/query.h), which
// design dominates at that bound, and how much of each front the other front dominates.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"

namespace tradeoff {

// A Pareto front as written in OUT/pareto.json (vertex values, sigma_on / sigma_off).
struct FrontFile {
  std::string scenario_name;
  std::vector<Objective> objectives;
  std::vector<ObjectiveValues> vertices;
  std::optional<ObjectiveValues> sigma_on, sigma_off;
};
// Throws InputError on a malformed file.
// Refuses (InputError) a file whose parsing could need more than `max_memory_bytes` (0: no cap).
FrontFile read_front_json(const std::string& path, std::size_t max_memory_bytes = 0);

struct DurationBound {
  double duration_s = 0.0;
  bool equality = false;  // E_duration = d (else E_duration <= d)
  std::string text() const;  // "E_duration <= 130 s" / "E_duration = 90 s"
};
// "<=130,<=120,=90" (a bare number means <=); InputError naming `field`.
std::vector<DurationBound> parse_duration_bounds(const std::string& text, const std::string& field);

// The bounds `compare` asks about when none are given, from the two fronts' vertices' E_duration
// (docs/outputs.md): "<= hi" with hi the longest any vertex of either front takes (no vertex is
// cut off), "= lo" with lo the larger of the two fronts' shortest (the shortest both fronts'
// vertices reach), and "<= (lo + hi) / 2" between them; each rounded up to three significant
// digits. Fewer bounds when they coincide; none when a front has no vertex.
std::vector<DurationBound> default_duration_bounds(const FrontFile& a, const FrontFile& b);

struct DesignAnswer {
  bool feasible = false;
  double p_targ_max = 0.0;   // max P_targ under the bound
  double p_coll_min = 0.0;   // min P_coll under the bound
  double energy_j = 0.0;     // min E_energy among the schedules reaching p_targ_max
  double p_coll_at_best = 0.0;  // P_coll of that schedule
  double duration_s = 0.0;      // E_duration of that schedule
};

struct ComparisonRow {
  DurationBound bound;
  DesignAnswer a, b;
  std::string verdict;  // "A dominates", "B dominates", "trade-off", "equal", "only A feasible", ...
};

struct Comparison {
  std::string name_a, name_b;
  std::vector<Objective> front_objectives;  // those both fronts optimize, on which they are compared
  std::string bounds_origin;  // how the bounds were chosen when derived (empty when given)
  std::vector<ComparisonRow> rows;
  // Vertices of one front weakly dominated by the other front (its downward closure), per count.
  std::size_t a_dominated_by_b = 0, b_dominated_by_a = 0;
  std::size_t a_vertices = 0, b_vertices = 0;
};

Comparison compare_designs(const TriangularMdp& mdp_a, const FrontFile& front_a, const TriangularMdp& mdp_b,
                           const FrontFile& front_b, const std::vector<DurationBound>& bounds);

std::string comparison_markdown(const Comparison& c);
void write_comparison_csv(const Comparison& c, std::ostream& out);

}  // namespace tradeoff
