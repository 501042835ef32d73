// Comparing the embedded solver with PRISM-games and PRISM (`tradeoff crosscheck`): every
// embedded Pareto vertex against its nearest PRISM-games vertex (and every PRISM-games vertex
// against the embedded ones), and PRISM's numerical query values against our LP's. The
// tolerance is stated with the result: PRISM-games prints 4 decimals (rounding up to 5e-5)
// and iterates to a relative precision, so |a - b| <= 5e-5 + 1e-5 |b| per objective; PRISM's
// LP is compared with 1e-9 + 1e-7 |b|, and the schedule read back from its adversary (6
// significant digits) with 1e-9 + 1e-4 |b|.
#pragma once

#include <string>
#include <vector>

#include "driver/prism_solver.h"
#include "solver/pareto_front.h"
#include "solver/query.h"

namespace tradeoff {

struct Tolerance {
  double absolute = 0.0;
  double relative = 0.0;
  // |a - b| <= absolute + relative |b|
  bool accepts(double a, double b) const;
  double bound(double b) const;
  std::string text() const;  // "5e-05 + 1e-05 |value|"
};

inline constexpr Tolerance kGamesVertexTolerance{5e-5, 1e-5};
inline constexpr Tolerance kPrismLpTolerance{1e-9, 1e-7};
inline constexpr Tolerance kAdversaryTolerance{1e-9, 1e-4};
// A vertex reproduced by PRISM's LP with point_query's constraints relaxed by 1e-9.
inline constexpr Tolerance kVertexStrategyTolerance{1e-8, 1e-4};

struct VertexMatch {
  int embedded = -1;  // index into the embedded front's vertices (-1: none)
  int prism = -1;     // index into PRISM-games' vertices (-1: none)
  std::vector<double> embedded_values, prism_values, difference;  // objective order
  bool within = false;
};

struct ParetoComparison {
  std::vector<Objective> objectives;
  Tolerance tolerance;
  // One row per embedded vertex (its nearest PRISM-games vertex), then one per PRISM-games
  // vertex that is no embedded vertex's nearest and has no embedded vertex within tolerance.
  std::vector<VertexMatch> rows;
  bool agree = true;
};

// Nearest = smallest max over objectives of |difference| / tolerance bound.
ParetoComparison compare_fronts(const ParetoFront& embedded, const PrismParetoResult& prism,
                                const Tolerance& tolerance = kGamesVertexTolerance);

struct QueryComparison {
  std::string query;      // e.g. "min E_energy s.t. P_targ>=0.99, P_coll<=0.01"
  std::string method;     // PRISM's method
  bool embedded_feasible = false, prism_feasible = false;
  double embedded_value = 0.0, prism_value = 0.0;
  Tolerance tolerance;
  // For LP runs with a strategy: the optimized objective of PRISM's schedule evaluated on our
  // MDP, compared with PRISM's value under kAdversaryTolerance.
  bool has_schedule = false;
  double schedule_value = 0.0;
  bool schedule_within = true;
  bool agree = true;
};

QueryComparison compare_query(const Query& query, const QueryResult& embedded,
                              const PrismQueryResult& prism);

// A Pareto vertex reproduced by PRISM's LP: point_query(vertex) is run with -lp; PRISM's value
// must equal the vertex's value of the optimized objective, and PRISM's strategy evaluated on
// our MDP must reproduce every objective of the vertex, both within kVertexStrategyTolerance
// (the adversary's 6 digits plus the 1e-9 relaxation of point_query's constraints).
struct VertexStrategyCheck {
  int vertex = -1;  // index into the embedded front
  Objective optimized = Objective::e_energy;
  bool prism_feasible = false;
  double prism_value = 0.0;
  std::vector<double> vertex_values, strategy_values;  // the front's objective order
  bool agree = false;
};

VertexStrategyCheck compare_vertex_strategy(const ParetoFront& front, int vertex,
                                            const PrismQueryResult& prism, Objective optimized);

std::string query_text(const Query& query);

}  // namespace tradeoff
