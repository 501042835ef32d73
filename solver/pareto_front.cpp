#include "solver/pareto_front.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/worker_threads.h"
#include "solver/compiled_mdp.h"
#include "solver/convex_hull.h"
#include "solver/evaluator.h"
#include "solver/front_lp.h"
#include "solver/weighted_sum.h"

namespace tradeoff {
namespace {

// Choices by position, packed with `bits` bits per state (1 when no state has more than two
// choices, as in the triangular MDPs), so that keeping every candidate's schedule costs
// |S| / 8 bytes each instead of |S|.
class PackedChoices {
 public:
  PackedChoices() = default;
  PackedChoices(const std::vector<std::uint8_t>& choice, int bits) : bits_(bits), n_(choice.size()) {
    data_.assign((n_ * bits_ + 63) / 64, 0);
    for (std::size_t p = 0; p < n_; ++p) {
      const std::size_t bit = p * bits_;
      data_[bit / 64] |= static_cast<std::uint64_t>(choice[p]) << (bit % 64);
    }
  }
  std::vector<std::uint8_t> unpack() const {
    std::vector<std::uint8_t> out(n_);
    const std::uint64_t mask = (1ull << bits_) - 1;
    for (std::size_t p = 0; p < n_; ++p) {
      const std::size_t bit = p * bits_;
      out[p] = static_cast<std::uint8_t>((data_[bit / 64] >> (bit % 64)) & mask);
    }
    return out;
  }

 private:
  int bits_ = 8;  // 1, 2, 4 or 8: a power of two, so a value never straddles two words
  std::size_t n_ = 0;
  std::vector<std::uint64_t> data_;
};

struct Candidate {
  ObjectiveValues values;
  PackedChoices choice;   // by position
  std::vector<double> z;  // normalized costs
};

struct FacetQuery {
  std::vector<double> w;  // non-negative weights on normalized costs
  double offset;          // w . z on the facet
  std::vector<std::uint32_t> key;
  Candidate found;
  bool beyond = false;
  bool skipped = false;  // not queried: a point found in the same round lies beyond it
};

// The truncation value of the box trick below; normalized costs lie in [0, 1].
constexpr double kBox = 2.0;

class FrontBuilder {
 public:
  FrontBuilder(const CompiledMdp& m, const std::vector<Objective>& objectives, const ParetoOptions& o)
      : m_(m), obj_(objectives), d_(static_cast<int>(objectives.size())), opt_(o) {
    std::uint32_t most = 1;
    for (std::uint32_t p = 0; p < m.state_count(); ++p) most = std::max(most, m.choice_end(p) - m.choice_begin(p));
    bits_ = most <= 2 ? 1 : most <= 4 ? 2 : most <= 16 ? 4 : 8;
  }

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
      for (FacetQuery& q : queries) {
        if (q.skipped) continue;
        // A point beyond the facet but within the tolerance of a known point proves it too.
        if (!q.beyond || !add_candidate(std::move(q.found))) proven.insert(q.key);
      }
      // Each round adds a point or proves a facet (the first query is never skipped), so
      // this terminates; the cap only guards against pathological inputs.
      if (candidates_.size() >= opt_.max_vertices) {
        stats_.complete = false;
        break;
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
      v.choice = to_states(m_, candidates_[c].choice.unpack());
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
    std::vector<std::uint8_t> choice;
    oracle.solve(primary, secondary_, choice);
    c.values = evaluate_deterministic(m_, choice);
    c.choice = PackedChoices(choice, bits_);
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
    // Point ids are stable across rounds (the proven-facet cache is keyed by them): candidate
    // c is id c (d+1), its copy with z_k = kBox is id c (d+1) + 1 + k.
    for (const Candidate& c : candidates_) {
      coords.insert(coords.end(), c.z.begin(), c.z.end());
      for (int k = 0; k < d_; ++k) {
        std::vector<double> z = c.z;
        z[k] = kBox;
        coords.insert(coords.end(), z.begin(), z.end());
      }
    }
    const std::vector<HullFacet> facets = convex_hull_facets(coords, d_);
    std::set<std::uint32_t> real_vertices;
    std::size_t lower = 0;
    for (const HullFacet& f : facets) {
      const double* n = f.normal.data();
      std::vector<std::uint32_t> key = f.vertices;
      std::vector<std::uint32_t> reals;
      for (std::uint32_t id : key)
        if (id % (d_ + 1) == 0) reals.push_back(id / (d_ + 1));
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
        q.w[k] = -n[k] > 1e-12 ? -n[k] : 0.0;  // rounding noise is not a weight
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

  // Queries the facets in batches of kBatch (whatever the thread count, so that the result does
  // not depend on it; up to kBatch threads share a batch). A facet that a point found earlier in this
  // round already lies beyond is not final, so it is skipped (left unproven) rather than
  // queried: the next round's hull replaces it. That keeps the number of weight queries near
  // (final facets + vertices) instead of (facets of every intermediate hull).
  void run_queries(std::vector<FacetQuery>& queries) {
    constexpr std::size_t kBatch = 2;
    const unsigned threads = std::clamp<unsigned>(opt_.threads, 1u, kBatch);
    std::vector<const Candidate*> found_this_round;
    std::vector<WeightedSumOracle> oracles;
    for (std::size_t t = 0; t < kBatch; ++t) oracles.emplace_back(m_);
    std::size_t next = 0;
    while (next < queries.size()) {
      std::vector<FacetQuery*> batch;
      while (next < queries.size() && batch.size() < kBatch) {
        FacetQuery& q = queries[next++];
        bool seen = false;
        for (const Candidate* c : found_this_round) {
          double s = 0.0;
          for (int k = 0; k < d_; ++k) s += q.w[k] * c->z[k];
          if (s < q.offset - opt_.tolerance) {
            seen = true;
            break;
          }
        }
        if (seen) {
          q.skipped = true;
          continue;
        }
        batch.push_back(&q);
      }
      auto work = [&](std::size_t b) {
        FacetQuery& q = *batch[b];
        q.found = query(oracles[b], q.w);
        double s = 0.0;
        for (int k = 0; k < d_; ++k) s += q.w[k] * q.found.z[k];
        q.beyond = s < q.offset - opt_.tolerance;
        if (!q.beyond) q.found = Candidate{};  // only new points keep their schedule
      };
      if (threads == 1 || batch.size() == 1) {
        for (std::size_t b = 0; b < batch.size(); ++b) work(b);
      } else {
        run_worker_threads(
            threads,
            [&](unsigned t) {
              for (std::size_t b = t; b < batch.size(); b += threads) work(b);
            },
            [] {});
      }
      stats_.oracle_calls += batch.size();
      for (FacetQuery* q : batch)
        if (q->beyond) found_this_round.push_back(&q->found);
    }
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
  int bits_ = 8;
  std::vector<Candidate> candidates_;
  ParetoStats stats_;
};

}  // namespace

ParetoFront compute_pareto_front(const TriangularMdp& mdp, const std::vector<Objective>& objectives,
                                 const ParetoOptions& options) {
  if (objectives.size() < 2 || objectives.size() > 4)
    throw std::invalid_argument("the Pareto front needs 2 to 4 objectives");
  // A tolerance <= 0 (or NaN) would let the refinement find "new" points forever.
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw std::invalid_argument("the Pareto tolerance must be in (0, 1)");
  for (std::size_t a = 0; a < objectives.size(); ++a)
    for (std::size_t b = a + 1; b < objectives.size(); ++b)
      if (objectives[a] == objectives[b]) throw std::invalid_argument("objective listed twice");
  CompiledMdp m(mdp);
  return FrontBuilder(m, objectives, options).run();
}

}  // namespace tradeoff
