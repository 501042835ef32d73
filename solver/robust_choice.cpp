#include "solver/robust_choice.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "solver/mixture.h"
#include "solver/robust_values.h"

namespace tradeoff {
namespace {

bool meets(const ObjectiveValues& bound, const std::vector<Constraint>& constraints) {
  for (const Constraint& c : constraints) {
    const double b = bound.get(c.objective);
    if (c.relation == Relation::at_least ? !(b >= c.bound) : !(b <= c.bound)) return false;
  }
  return true;
}

// Better for the query: its optimized objective's bound; without one, the higher guaranteed P_targ.
bool better(const ObjectiveValues& a, const ObjectiveValues& b, const Query& q) {
  const Objective o = q.optimize.value_or(Objective::p_targ);
  const bool maximize = q.optimize ? q.maximize : true;
  return maximize ? a.get(o) > b.get(o) : a.get(o) < b.get(o);
}

std::vector<ConstraintMiss> misses(const ObjectiveValues& bound, const ObjectiveValues& estimate,
                                   const std::vector<Constraint>& constraints) {
  std::vector<ConstraintMiss> out;
  for (const Constraint& c : constraints) {
    ConstraintMiss m{c, bound.get(c.objective), estimate.get(c.objective), 0.0};
    m.miss = std::max(0.0, c.relation == Relation::at_least ? c.bound - m.guarantee : m.guarantee - c.bound);
    out.push_back(m);
  }
  return out;
}

// A miss in comparable units: probabilities as they are, expectations relative to their bound.
double relative_miss(const ConstraintMiss& m) {
  const bool probability = m.constraint.objective == Objective::p_targ || m.constraint.objective == Objective::p_coll;
  return probability ? m.miss : m.miss / std::max(1e-12, std::abs(m.constraint.bound));
}

}  // namespace

double particles_to_meet(double particles, double estimate, double guarantee, const Constraint& c) {
  const double margin = c.relation == Relation::at_least ? estimate - c.bound : c.bound - estimate;
  if (!(margin > 0.0)) return INFINITY;
  const double width = std::abs(guarantee - estimate);
  return particles * (width / margin) * (width / margin);
}

RobustChoice robust_choice(const TriangularMdp& mdp, const IntervalMdp& imdp, const ParetoFront& front,
                           const Query& query) {
  RobustChoice best;
  const double particles = static_cast<double>(mdp.particles());
  double nearest_particles = INFINITY, nearest_miss = INFINITY;
  // `vertex`: 1-based for a vertex, 0 for the other candidates.
  auto consider = [&](const Policy& p, const std::string& what, const ObjectiveValues& estimate, std::size_t vertex) {
    ++best.candidates;
    const ObjectiveValues bound = robust_bounds(imdp, p);
    if (!meets(bound, query.constraints)) {
      if (best.feasible) return;
      // Which candidate would need the fewest particles, or else misses least.
      const std::vector<ConstraintMiss> m = misses(bound, estimate, query.constraints);
      double need = 0.0, worst = 0.0;
      for (const ConstraintMiss& x : m) {
        need = std::max(need, particles_to_meet(particles, x.estimate, x.guarantee, x.constraint));
        worst = std::max(worst, relative_miss(x));
      }
      if (std::isfinite(need) ? need < nearest_particles
                              : !std::isfinite(nearest_particles) && worst < nearest_miss) {
        nearest_particles = need;
        nearest_miss = worst;
        best.nearest_description = what;
        best.nearest_misses = m;
        best.particles_needed = need;
      }
      return;
    }
    if (vertex && (!best.best_vertex || better(bound, best.best_vertex_bound, query))) {
      best.best_vertex = vertex;
      best.best_vertex_bound = bound;
    }
    if (best.feasible && !better(bound, best.bound, query)) return;
    best.feasible = true;
    best.policy = p;
    best.bound = bound;
    best.description = what;
  };
  const std::size_t V = front.vertices.size();
  for (std::size_t v = 0; v < V; ++v)
    consider(Policy::deterministic(mdp, front.vertices[v].choice), fmt::format("vertex {}", v + 1),
             front.vertices[v].values, v + 1);
  for (std::size_t a = 0; a < V; ++a)
    for (std::size_t b = a + 1; b < V; ++b) {
      if (V > 40 && b != a + 1) continue;
      for (int k = 1; k < 20; ++k) {
        const double w = k / 20.0;
        // A mixture's values are the same mixture of its vertices' (solver/mixture.h).
        ObjectiveValues estimate;
        for (Objective o : all_objectives())
          estimate.set(o, (1 - w) * front.vertices[a].values.get(o) + w * front.vertices[b].values.get(o));
        consider(mixture_policy(mdp, {front.vertices[a].choice, front.vertices[b].choice}, {1 - w, w}),
                 fmt::format("{:.2f} x vertex {} + {:.2f} x vertex {}", 1 - w, a + 1, w, b + 1), estimate, 0);
      }
    }
  for (Objective o : all_objectives()) {
    const RobustOptimum opt = robust_optimum(imdp, o);
    best.best_reachable.set(o, opt.value);
    const Policy p = Policy::deterministic(mdp, opt.choice);
    consider(p, fmt::format("the robust optimum of {}", objective_name(o)), evaluate_policy(mdp, p), 0);
  }
  if (best.feasible) {
    best.nearest_description.clear();
    best.nearest_misses.clear();
    best.particles_needed = 0.0;
  }
  return best;
}

}  // namespace tradeoff
