// The exact Pareto front of an acyclic MDP for 2 to 4 objectives (DESIGN.md "Objectives and the
// solver"). The achievable set is a convex polytope whose vertices are deterministic memoryless
// schedules; compute_pareto_front finds every Pareto vertex by weighted sums (WeightedSumOracle)
// and convex-hull refinement with Qhull on normalized objectives, until every lower facet of the
// hull is proven by a weight query. Tolerance policy: docs/solver.md.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"

namespace tradeoff {

struct ParetoOptions {
  // A facet is proven when the best schedule for its normal lies beyond it by at most this,
  // in normalized objective units (each objective scaled to [0, 1] over all schedules).
  double tolerance = 1e-9;
  unsigned threads = 1;             // weight queries of one refinement round run in parallel
  std::size_t max_vertices = 200000;  // safety stop; ParetoStats::complete says if reached
};

struct ParetoVertex {
  ObjectiveValues values;           // every objective, evaluated on `choice` by a forward pass
  std::vector<std::uint8_t> choice;  // deterministic schedule: choice index per MDP state id
  // The prediction's sampling error (solver/prediction_error.h), filled by make_pareto_report.
  ObjectiveValues standard_error = ObjectiveValues::unknown();
  // The robust guarantee (solver/interval_mdp.h): P_targ's lower, the others' upper bound with
  // confidence 1 - beta; NaN without the data. Filled by make_pareto_report.
  ObjectiveValues robust_bound = ObjectiveValues::unknown();
  // A bounded MDP's gap under this schedule: the probability of reaching a state beyond the
  // window (abstraction/window_gap.h). 0 for a full MDP. Filled by make_pareto_report.
  double gap = 0.0;
};

struct ParetoStats {
  std::size_t oracle_calls = 0;
  std::size_t hull_rounds = 0;
  std::size_t facets = 0;           // lower facets of the final hull
  std::size_t candidate_points = 0; // points found, before keeping only hull vertices
  bool complete = true;             // false if max_vertices stopped the refinement
  double time_s = 0.0;
};

struct ParetoFront {
  std::vector<Objective> objectives;
  std::vector<ParetoVertex> vertices;  // sorted by the objectives in order, best first
  // Normalization used for the hull and the tolerance: cost_k -> (cost_k - lo_k) / range_k, the
  // range taken over all schedules (1 where an objective is constant).
  std::vector<double> cost_lo, cost_range;
  double tolerance = 0.0;
  ParetoStats stats;
  int affine_dimension = 0;  // of the vertex set: 0 a point, 1 a segment, ...
};

// Throws InputError for a cyclic MDP, std::invalid_argument for a bad objective list.
ParetoFront compute_pareto_front(const TriangularMdp& mdp, const std::vector<Objective>& objectives,
                                 const ParetoOptions& options = {});

}  // namespace tradeoff
