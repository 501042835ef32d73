#include "driver/crosscheck.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace tradeoff {
namespace {

std::vector<double> in_order(const ObjectiveValues& v, const std::vector<Objective>& objectives) {
  std::vector<double> out;
  for (Objective o : objectives) out.push_back(v.get(o));
  return out;
}

// max_k |a_k - b_k| / bound_k: <= 1 means within tolerance.
double scaled_distance(const std::vector<double>& a, const std::vector<double>& b,
                       const Tolerance& tol) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]) / tol.bound(b[k]));
  }
  return worst;
}

VertexMatch make_row(int e, int p, const std::vector<std::vector<double>>& emb,
                     const std::vector<std::vector<double>>& prism, const Tolerance& tol) {
  VertexMatch row;
  row.embedded = e;
  row.prism = p;
  if (e >= 0) row.embedded_values = emb[e];
  if (p >= 0) row.prism_values = prism[p];
  if (e >= 0 && p >= 0) {
    for (std::size_t k = 0; k < emb[e].size(); ++k) {
      row.difference.push_back(prism[p][k] - emb[e][k]);
    }
    row.within = scaled_distance(prism[p], emb[e], tol) <= 1.0;
  }
  return row;
}

}  // namespace

bool Tolerance::accepts(double a, double b) const {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= bound(b);
}

double Tolerance::bound(double b) const { return absolute + relative * std::abs(b); }

std::string Tolerance::text() const { return fmt::format("{:g} + {:g} |value|", absolute, relative); }

ParetoComparison compare_fronts(const ParetoFront& embedded, const PrismParetoResult& prism,
                                const Tolerance& tolerance) {
  ParetoComparison cmp;
  cmp.objectives = embedded.objectives;
  cmp.tolerance = tolerance;
  std::vector<std::vector<double>> emb, pg;
  for (const auto& v : embedded.vertices) emb.push_back(in_order(v.values, cmp.objectives));
  for (const auto& v : prism.vertices) pg.push_back(in_order(v, cmp.objectives));

  // Distances are always scaled_distance(PRISM point, embedded point): the tolerance's relative
  // term is taken on the embedded (exact) value.
  auto nearest = [&](const std::vector<std::vector<double>>& set, auto distance_to) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < set.size(); ++k) {
      double d = distance_to(set[k]);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    return std::pair{best, best_d};
  };

  std::vector<bool> used(pg.size(), false);
  for (std::size_t e = 0; e < emb.size(); ++e) {
    auto [p, d] = nearest(pg, [&](const auto& q) { return scaled_distance(q, emb[e], tolerance); });
    VertexMatch row = make_row(static_cast<int>(e), p, emb, pg, tolerance);
    if (p >= 0) used[p] = true;
    cmp.agree = cmp.agree && row.within;
    cmp.rows.push_back(std::move(row));
  }
  for (std::size_t p = 0; p < pg.size(); ++p) {
    if (used[p]) continue;
    auto [e, d] = nearest(emb, [&](const auto& q) { return scaled_distance(pg[p], q, tolerance); });
    if (e >= 0 && d <= 1.0) continue;  // a near-duplicate of a matched vertex
    VertexMatch row = make_row(-1, static_cast<int>(p), emb, pg, tolerance);
    if (e >= 0) {
      row.embedded_values = emb[e];
      for (std::size_t k = 0; k < pg[p].size(); ++k) row.difference.push_back(pg[p][k] - emb[e][k]);
    }
    row.within = false;
    cmp.agree = false;
    cmp.rows.push_back(std::move(row));
  }
  if (emb.empty() || pg.empty()) cmp.agree = emb.empty() && pg.empty();
  return cmp;
}

std::string query_text(const Query& query) {
  std::string text = query.optimize ? fmt::format("{} {}", query.maximize ? "max" : "min",
                                                  objective_name(*query.optimize))
                                    : std::string("feasible");
  for (std::size_t k = 0; k < query.constraints.size(); ++k) {
    text += (k == 0 ? " s.t. " : ", ") + constraint_text(query.constraints[k]);
  }
  return text;
}

VertexStrategyCheck compare_vertex_strategy(const ParetoFront& front, int vertex,
                                            const PrismQueryResult& prism, Objective optimized) {
  VertexStrategyCheck check;
  check.vertex = vertex;
  check.optimized = optimized;
  check.prism_feasible = prism.status == QueryStatus::optimal;
  check.prism_value = prism.prism_value;
  const ObjectiveValues& v = front.vertices.at(static_cast<std::size_t>(vertex)).values;
  check.vertex_values = in_order(v, front.objectives);
  check.agree = check.prism_feasible && prism.has_strategy &&
                kVertexStrategyTolerance.accepts(prism.prism_value, v.get(optimized));
  if (prism.has_strategy) {
    check.strategy_values = in_order(prism.evaluated, front.objectives);
    for (std::size_t k = 0; k < front.objectives.size(); ++k) {
      check.agree = check.agree &&
                    kVertexStrategyTolerance.accepts(check.strategy_values[k], check.vertex_values[k]);
    }
  }
  return check;
}

QueryComparison compare_query(const Query& query, const QueryResult& embedded,
                              const PrismQueryResult& prism) {
  QueryComparison cmp;
  cmp.query = query_text(query);
  cmp.method = prism.method;
  cmp.tolerance = kPrismLpTolerance;
  if (prism.method != "lp") cmp.tolerance = Tolerance{1e-6, 1e-5};  // value iteration
  cmp.embedded_feasible = embedded.status == QueryStatus::optimal;
  cmp.prism_feasible = prism.status == QueryStatus::optimal;
  if (query.optimize) {
    cmp.embedded_value = embedded.values.get(*query.optimize);
    cmp.prism_value = prism.prism_value;
  } else {
    cmp.embedded_value = cmp.embedded_feasible ? 1.0 : 0.0;
    cmp.prism_value = cmp.prism_feasible ? 1.0 : 0.0;
  }
  cmp.agree = cmp.embedded_feasible == cmp.prism_feasible;
  if (cmp.agree && cmp.embedded_feasible && query.optimize) {
    cmp.agree = cmp.tolerance.accepts(cmp.prism_value, cmp.embedded_value);
  }
  if (prism.has_strategy && query.optimize) {
    cmp.has_schedule = true;
    cmp.schedule_value = prism.evaluated.get(*query.optimize);
    cmp.schedule_within = kAdversaryTolerance.accepts(cmp.schedule_value, prism.prism_value);
    cmp.agree = cmp.agree && cmp.schedule_within;
  }
  return cmp;
}

}  // namespace tradeoff
