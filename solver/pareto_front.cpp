#include "solver/pareto_front.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "solver/compiled_mdp.h"
#include "solver/convex_hull.h"
#include "solver/evaluator.h"
#include "solver/front_lp.h"
#include "solver/weighted_sum.h"

namespace tradeoff {
namespace {

struct Candidate {
  ObjectiveValues values;
  std::vector<std::uint8_t> choice;  // by position
  std::vector<double> z;             // normalized costs
};

struct FacetQuery {
  std::vector<double> w;  // non-negative weights on normalized costs
  double offset;          // w . z on the facet
  std::vector<std::uint32_t> key;
  Candidate found;
  bool beyond = false;
};

// The truncation value of the box trick below; normalized costs lie in [0, 1].
constexpr double kBox = 2.0;

class FrontBuilder {
 public:
  FrontBuilder(const CompiledMdp& m, const std::vector<Objective>& objectives, const ParetoOptions& o)
      : m_(m), obj_(objectives), d_(static_cast<int>(objectives.size())), opt_(o) {}

  ParetoFront run() {
    const auto t0 = std::chrono::steady_clock::now();
    ParetoFront front;
    front.objectives = obj_;
    front.tolerance = opt_.tolerance;
    compute_ranges();
    front.cost_lo = lo_;
    front.cost_range = range_;

    // Secondary weights: the sum of all normalized costs, so that a primary weight vector
    // with zeros still returns a Pareto-optimal schedule.
    for (int k = 0; k < d_; ++k) secondary_[idx(k)] = 1.0 / range_[k];

    // One lexicographic optimum per objective seeds the hull.
    WeightedSumOracle oracle(m_);
    for (int k = 0; k < d_; ++k) {
      std::vector<double> w(d_, 0.0);
      w[k] = 1.0;
      add_candidate(query(oracle, w));
    }

    std::set<std::vector<std::uint32_t>> proven;
    std::vector<std::uint32_t> hull_real_vertices;
    while (true) {
      ++stats_.hull_rounds;
      std::vector<FacetQuery> queries;
      hull_real_vertices = lower_hull(queries, proven);
      if (queries.empty()) break;
      run_queries(queries);
      bool added = false;
      for (FacetQuery& q : queries) {
        if (q.beyond && candidates_.size() < opt_.max_vertices)
          added = add_candidate(std::move(q.found)) || added;
        else if (!q.beyond)
          proven.insert(q.key);
      }
      if (!added) {
        // Every query either proved its facet or hit the vertex cap.
        stats_.complete = candidates_.size() < opt_.max_vertices;
        if (!stats_.complete) break;
      }
    }
    stats_.candidate_points = candidates_.size();

    // Keep the hull vertices that no convex combination of the others weakly dominates
    // within the tolerance (Qhull's merging is exact only up to rounding).
    std::vector<std::uint32_t> keep = hull_real_vertices;
    std::sort(keep.begin(), keep.end());
    if (keep.size() > 1 && keep.size() <= 4000) {
      std::vector<std::uint32_t> kept;
      for (std::size_t a = 0; a < keep.size(); ++a) {
        std::vector<CostPoint> others;
        for (std::uint32_t b : kept) others.push_back(candidates_[b].z);
        for (std::size_t b = a + 1; b < keep.size(); ++b) others.push_back(candidates_[keep[b]].z);
        if (!in_downward_closure(others, candidates_[keep[a]].z, opt_.tolerance)) kept.push_back(keep[a]);
      }
      keep = std::move(kept);
    }
    for (std::uint32_t c : keep) {
      ParetoVertex v;
      v.values = candidates_[c].values;
      v.choice = to_states(m_, candidates_[c].choice);
      front.vertices.push_back(std::move(v));
    }
    std::sort(front.vertices.begin(), front.vertices.end(),
              [&](const ParetoVertex& a, const ParetoVertex& b) {
                for (Objective o : obj_)
                  if (a.values.cost(o) != b.values.cost(o)) return a.values.cost(o) < b.values.cost(o);
                return false;
              });
    front.affine_dimension = affine_dimension(keep);
    stats_.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    front.stats = stats_;
    return front;
  }

 private:
  int idx(int k) const { return static_cast<int>(obj_[k]); }

  std::vector<double> normalize(const ObjectiveValues& v) const {
    std::vector<double> z(d_);
    for (int k = 0; k < d_; ++k) z[k] = (v.cost(obj_[k]) - lo_[k]) / range_[k];
    return z;
  }

  void compute_ranges() {
    WeightedSumOracle oracle(m_);
    std::vector<std::uint8_t> choice;
    lo_.assign(d_, 0.0);
    range_.assign(d_, 1.0);
    for (int k = 0; k < d_; ++k) {
      CostWeights w{};
      w[idx(k)] = 1.0;
      oracle.solve(w, CostWeights{}, choice);
      const double lo = evaluate_deterministic(m_, choice).cost(obj_[k]);
      w[idx(k)] = -1.0;
      oracle.solve(w, CostWeights{}, choice);
      const double hi = evaluate_deterministic(m_, choice).cost(obj_[k]);
      stats_.oracle_calls += 2;
      lo_[k] = lo;
      const double r = hi - lo;
      range_[k] = r > 1e-12 * std::max(1.0, std::abs(lo)) ? r : 1.0;
    }
  }

  Candidate query(WeightedSumOracle& oracle, const std::vector<double>& w) const {
    CostWeights primary{};
    for (int k = 0; k < d_; ++k) primary[idx(k)] = w[k] / range_[k];
    Candidate c;
    oracle.solve(primary, secondary_, c.choice);
    c.values = evaluate_deterministic(m_, c.choice);
    c.z = normalize(c.values);
    return c;
  }

  // Adds a point unless one within the tolerance (max norm) is known already.
  bool add_candidate(Candidate c) {
    for (const Candidate& o : candidates_) {
      double dist = 0.0;
      for (int k = 0; k < d_; ++k) dist = std::max(dist, std::abs(o.z[k] - c.z[k]));
      if (dist <= opt_.tolerance) return false;
    }
    candidates_.push_back(std::move(c));
    return true;
  }

  // Hull of the candidates plus, for each candidate and objective k, its copy with z_k set to
  // kBox. That set is conv(P) + R^d_+ truncated at kBox: always full-dimensional (so Qhull
  // never sees a flat input, whatever the front's own dimension), and its facets through real
  // points are exactly the lower facets, with outward normals <= 0. Returns the real points
  // that are hull vertices and queues a query for every unproven lower facet.
  std::vector<std::uint32_t> lower_hull(std::vector<FacetQuery>& queries,
                                        const std::set<std::vector<std::uint32_t>>& proven) {
    const auto r = static_cast<std::uint32_t>(candidates_.size());
    std::vector<double> coords;
    coords.reserve(static_cast<std::size_t>(r) * (d_ + 1) * d_);
    for (const Candidate& c : candidates_) coords.insert(coords.end(), c.z.begin(), c.z.end());
    for (const Candidate& c : candidates_)
      for (int k = 0; k < d_; ++k) {
        std::vector<double> z = c.z;
        z[k] = kBox;
        coords.insert(coords.end(), z.begin(), z.end());
      }
    const std::vector<HullFacet> facets = convex_hull_facets(coords, d_);
    std::set<std::uint32_t> real_vertices;
    std::size_t lower = 0;
    for (const HullFacet& f : facets) {
      const double* n = f.normal.data();
      std::vector<std::uint32_t> key = f.vertices;
      std::vector<std::uint32_t> reals;
      for (std::uint32_t id : key)
        if (id < r) reals.push_back(id);
      if (reals.empty()) continue;
      bool is_lower = true;
      for (int k = 0; k < d_; ++k)
        if (n[k] > 1e-9) is_lower = false;
      if (!is_lower) continue;  // cannot happen for facets through real points; be safe
      ++lower;
      real_vertices.insert(reals.begin(), reals.end());
      if (proven.count(key)) continue;
      FacetQuery q;
      q.w.resize(d_);
      double norm = 0.0;
      for (int k = 0; k < d_; ++k) {
        q.w[k] = std::max(0.0, -n[k]);
        norm += q.w[k] * q.w[k];
      }
      norm = std::sqrt(norm);
      for (double& x : q.w) x /= norm;
      q.offset = std::numeric_limits<double>::infinity();
      for (std::uint32_t id : reals) {
        double s = 0.0;
        for (int k = 0; k < d_; ++k) s += q.w[k] * candidates_[id].z[k];
        q.offset = std::min(q.offset, s);
      }
      q.key = std::move(key);
      queries.push_back(std::move(q));
    }
    stats_.facets = lower;
    return {real_vertices.begin(), real_vertices.end()};
  }

  void run_queries(std::vector<FacetQuery>& queries) {
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
      WeightedSumOracle oracle(m_);
      for (std::size_t i; (i = next.fetch_add(1)) < queries.size();) {
        FacetQuery& q = queries[i];
        q.found = query(oracle, q.w);
        double s = 0.0;
        for (int k = 0; k < d_; ++k) s += q.w[k] * q.found.z[k];
        q.beyond = s < q.offset - opt_.tolerance;
      }
    };
    const unsigned threads = std::max(1u, std::min<unsigned>(opt_.threads, queries.size()));
    if (threads == 1) {
      worker();
    } else {
      std::vector<std::thread> pool;
      for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
      for (auto& t : pool) t.join();
    }
    stats_.oracle_calls += queries.size();
  }

  int affine_dimension(const std::vector<std::uint32_t>& ids) const {
    if (ids.size() <= 1) return 0;
    Eigen::MatrixXd diff(d_, ids.size() - 1);
    for (std::size_t a = 1; a < ids.size(); ++a)
      for (int k = 0; k < d_; ++k) diff(k, a - 1) = candidates_[ids[a]].z[k] - candidates_[ids[0]].z[k];
    Eigen::FullPivLU<Eigen::MatrixXd> lu(diff);
    lu.setThreshold(1e-9);
    return static_cast<int>(lu.rank());
  }

  const CompiledMdp& m_;
  std::vector<Objective> obj_;
  int d_;
  ParetoOptions opt_;
  std::vector<double> lo_, range_;
  CostWeights secondary_{};
  std::vector<Candidate> candidates_;
  ParetoStats stats_;
};

}  // namespace

ParetoFront compute_pareto_front(const TriangularMdp& mdp, const std::vector<Objective>& objectives,
                                 const ParetoOptions& options) {
  if (objectives.size() < 2 || objectives.size() > 4)
    throw std::invalid_argument("the Pareto front needs 2 to 4 objectives");
  for (std::size_t a = 0; a < objectives.size(); ++a)
    for (std::size_t b = a + 1; b < objectives.size(); ++b)
      if (objectives[a] == objectives[b]) throw std::invalid_argument("objective listed twice");
  CompiledMdp m(mdp);
  return FrontBuilder(m, objectives, options).run();
}

}  // namespace tradeoff
