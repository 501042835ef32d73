// The schedules `tradeoff run` validates and reports, chosen on the solver's front: sigma_on,
// sigma_off, the cheapest point at least as good as sigma_on in P_targ and P_coll ("matched"),
// and one trade-off point (minimum energy with P_targ >= 0.97, or the closest feasible); with
// several modules also every other module's sigma_on ("sigma_on_NAME") and the trade-off point
// with each module alone ("tradeoff_NAME"). Every call into the solver that `run` makes goes
// through compute_design_points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/pareto_report.h"
#include "solver/prediction_error.h"
#include "solver/schedule.h"

namespace tradeoff {

struct DesignPoint {
  std::string name;         // "sigma_on", "sigma_off", "matched", "tradeoff"
  std::string description;  // how it was chosen, for the report
  Schedule schedule;
  ObjectiveValues values;   // the schedule evaluated on the MDP
  ObjectiveValues standard_error = ObjectiveValues::unknown();  // of `values` (solver/prediction_error.h)
  std::optional<Prediction> held_out;
  // With confidence 1 - beta: P_targ at least, the others at most (solver/interval_mdp.h).
  ObjectiveValues robust_bound = ObjectiveValues::unknown();  // the schedule on a second, independent MDP (`--held-out`)
  bool feasible = true;     // false: the query was infeasible and this is the closest point
  double gap = 0.0;         // a bounded MDP's mass beyond the window under this schedule
};

struct DesignOptions {
  double tradeoff_min_p_targ = 0.97;
  unsigned threads = 1;
  double tolerance = 1e-9;  // Pareto facet tolerance (docs/solver.md)
  double beta = kDefaultRobustBeta;  // the robust guarantees' confidence is 1 - beta
};

struct DesignAnalysis {
  ParetoReport report;              // front + sigma_on / sigma_off placement
  std::vector<DesignPoint> points;  // in the order above
  // The interval MDP all the robust bounds came from (none without the data); it refers to the
  // MDP compute_design_points was given.
  std::optional<IntervalMdp> robust_model;
};

DesignAnalysis compute_design_points(const TriangularMdp& mdp, const std::vector<Objective>& objectives,
                                     const DesignOptions& options);

}  // namespace tradeoff
