#include "validation/design_points.h"

#include <cmath>
#include <fmt/format.h>

#include "abstraction/window_gap.h"
#include "solver/robust_values.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/prediction_error.h"
#include "solver/off_path.h"
#include "solver/query.h"
#include "solver/reference_schedules.h"
#include "solver/single_module.h"

namespace tradeoff {
namespace {

DesignPoint from_policy(const TriangularMdp& mdp, const IntervalMdp* imdp, std::string name, std::string description,
                        const Policy& policy) {
  DesignPoint p;
  p.name = std::move(name);
  p.description = std::move(description);
  p.schedule = schedule_from_policy(mdp, policy);
  // Everything is evaluated on the schedule as written to its file, not on the solver's policy.
  const Policy written = policy_from_schedule(mdp, p.schedule);
  const Prediction prediction = predict(mdp, written);
  p.values = prediction.value;
  p.standard_error = prediction.se;
  if (imdp) p.robust_bound = robust_bounds(*imdp, written);
  p.gap = pruned_mass(mdp, [&](StateId s, std::size_t k) { return written.probability(s, k); });
  return p;
}

DesignPoint from_query(const TriangularMdp& mdp, const IntervalMdp* imdp, std::string name, const Query& q,
                       const std::string& what) {
  // The LP's rows where nothing flows follow the off-path rule (solver/off_path.h); sigma_on and
  // sigma_off are written as defined, at every state.
  const QueryResult r = solve_query(mdp, q);
  if (r.status == QueryStatus::optimal)
    return from_policy(mdp, imdp, std::move(name), what, with_canonical_off_path(mdp, r.policy));
  DesignPoint p = from_policy(mdp, imdp, std::move(name),
                              what + fmt::format(" — infeasible; the closest achievable point (every "
                                                 "constraint relaxed by {:.4g} of its range; the least "
                                                 "E_energy there, and no schedule dominates it)",
                                                 r.relaxation),
                              with_canonical_off_path(mdp, r.closest_policy));
  p.feasible = false;
  return p;
}

}  // namespace

DesignAnalysis compute_design_points(const TriangularMdp& mdp, const std::vector<Objective>& objectives,
                                     const DesignOptions& options) {
  ParetoOptions po;
  po.threads = options.threads;
  po.tolerance = options.tolerance;
  std::optional<IntervalMdp> robust_model = interval_mdp_if_possible(mdp, options.beta);
  const IntervalMdp* imdp = robust_model ? &*robust_model : nullptr;
  DesignAnalysis a{make_pareto_report(mdp, compute_pareto_front(mdp, objectives, po), options.beta, imdp), {},
                   std::move(robust_model)};
  imdp = a.robust_model ? &*a.robust_model : nullptr;
  const ObjectiveValues on = a.report.sigma_on->values;

  a.points.push_back(from_policy(mdp, imdp, "sigma_on", "localization on at every waypoint (`on` at every s_i^i)",
                                 Policy::deterministic(mdp, a.report.sigma_on->choice)));
  a.points.push_back(from_policy(mdp, imdp, "sigma_off", "localization never used after the start (`off` everywhere)",
                                 Policy::deterministic(mdp, a.report.sigma_off->choice)));
  {
    // A hair of slack so that sigma_on itself is feasible despite LP rounding.
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, on.p_targ - 1e-9},
                     {Objective::p_coll, Relation::at_most, on.p_coll + 1e-9}};
    q.closest_not_dominated_in = objectives;
    a.points.push_back(from_query(mdp, imdp, "matched", q,
                                  fmt::format("minimum E_energy with P_targ >= {:.4f} and P_coll <= {:.4f} "
                                              "(sigma_on's)",
                                              on.p_targ, on.p_coll)));
  }
  {
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, options.tradeoff_min_p_targ}};
    // Infeasible: the closest point is settled on the front, never dominated (solver/query.h).
    q.closest_not_dominated_in = objectives;
    a.points.push_back(from_query(mdp, imdp, "tradeoff", q,
                                  fmt::format("minimum E_energy with P_targ >= {}", options.tradeoff_min_p_targ)));
  }
  // With several modules: every other module's sigma_on, and for every module the trade-off
  // point with that module alone, the answer the joint schedule is measured against.
  const std::vector<std::string>& names = mdp.module_names();
  for (std::size_t m = 0; m < a.report.more_sigma_on.size(); ++m)
    a.points.push_back(from_policy(mdp, imdp, "sigma_on_" + names[m + 1],
                                   fmt::format("{} on at every waypoint (`on:{}` at every s_i^i)", names[m + 1], names[m + 1]),
                                   Policy::deterministic(mdp, a.report.more_sigma_on[m].choice)));
  for (int m = 0; m < mdp.modules() && mdp.modules() > 1; ++m) {
    const std::string& name = names[static_cast<std::size_t>(m)];
    const TriangularMdp alone = restricted_to_module(mdp, m);
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, options.tradeoff_min_p_targ}};
    q.closest_not_dominated_in = objectives;
    const QueryResult r = solve_query(alone, q);
    const bool optimal = r.status == QueryStatus::optimal;
    // Made on the restricted MDP, written as a schedule of the whole one.
    const Schedule schedule =
        schedule_from_policy(alone, with_canonical_off_path(alone, optimal ? r.policy : r.closest_policy));
    std::string what = fmt::format("minimum E_energy with P_targ >= {} using {} only", options.tradeoff_min_p_targ, name);
    if (!optimal)
      what += fmt::format(" — infeasible; the closest achievable point with {} alone (every constraint relaxed by "
                          "{:.4g} of its range)",
                          name, r.relaxation);
    DesignPoint p = from_policy(mdp, imdp, "tradeoff_" + name, what, policy_from_schedule(mdp, schedule));
    p.feasible = optimal;
    a.points.push_back(std::move(p));
  }
  // Say where a chosen point coincides with an earlier one (the runs are still independent).
  for (std::size_t k = 2; k < a.points.size(); ++k)
    for (std::size_t m = 0; m < k; ++m) {
      const ObjectiveValues& x = a.points[k].values;
      const ObjectiveValues& y = a.points[m].values;
      bool same = true;
      for (Objective o : all_objectives()) same = same && std::abs(x.get(o) - y.get(o)) <= 1e-9 * (1.0 + std::abs(y.get(o)));
      if (same) {
        a.points[k].description += " (the same point as " + a.points[m].name + ")";
        break;
      }
    }
  return a;
}

}  // namespace tradeoff
