// Independent expectations for exporter tests: optimal single-objective values of an acyclic
// MDP by one backward pass (memoized recursion), ignoring probability-1 self-loops.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::test {

enum class Optimum { min, max };

// value(s) = opt over choices of [ reward(choice) + sum_t p_t value(t) ], with value = 1 in
// `goal` (reachability; reward 0) or reward-only when goal >= state_count().
inline double optimal_value(const TriangularMdp& mdp, StateId goal, Optimum opt,
                            double (*reward)(const Choice&) = nullptr) {
  std::vector<double> memo(mdp.state_count(), std::numeric_limits<double>::quiet_NaN());
  std::function<double(StateId)> value = [&](StateId s) -> double {
    if (s == goal) return 1.0;
    if (!std::isnan(memo[s])) return memo[s];
    const MdpState& st = mdp.state(s);
    double best = opt == Optimum::min ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity();
    for (const Choice& c : st.choices) {
      double v = reward ? reward(c) : 0.0;
      for (const Transition& t : c.transitions)
        if (t.target != s) v += t.probability * value(t.target);
      best = opt == Optimum::min ? std::min(best, v) : std::max(best, v);
    }
    return memo[s] = best;
  };
  return value(mdp.initial());
}

inline double energy_of(const Choice& c) { return c.energy_j; }
inline double energy_loc_of(const Choice& c) { return c.energy_loc_j; }
inline double duration_of(const Choice& c) { return c.duration_s; }

}  // namespace tradeoff::test
