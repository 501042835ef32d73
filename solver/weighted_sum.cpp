#include "solver/weighted_sum.h"

#include <cmath>

namespace tradeoff {

double WeightedSumOracle::solve(const CostWeights& primary, const CostWeights& secondary,
                                std::vector<std::uint8_t>& choice, double tie_tolerance) {
  const CompiledMdp& m = mdp_;
  const std::uint32_t n = m.state_count();
  v1_.resize(n);
  v2_.resize(n);
  choice.resize(n);
  const auto idx = [](Objective o) { return static_cast<int>(o); };
  const double pe = primary[idx(Objective::e_energy)], pl = primary[idx(Objective::e_energy_loc)],
               pd = primary[idx(Objective::e_duration)];
  const double se = secondary[idx(Objective::e_energy)], sl = secondary[idx(Objective::e_energy_loc)],
               sd = secondary[idx(Objective::e_duration)];
  // The secondary pass doubles the work; it only matters when a primary weight is zero (a
  // positive weighted sum already has only Pareto-optimal minimizers).
  bool use_secondary = false;
  for (int k = 0; k < 5; ++k)
    if (secondary[k] != 0.0 && primary[k] == 0.0) use_secondary = true;
  const double* tp = m.trans_probabilities().data();
  const std::uint32_t* tt = m.trans_targets().data();
  double* v1 = v1_.data();
  double* v2 = v2_.data();
  // Reward arrays with a zero weight are not read at all: the pass is memory-bound.
  const double* energy = m.energy_data();
  const double* loc = m.energy_loc_data();
  const double* dur = m.duration_data();
  const bool ue = pe != 0.0 || (use_secondary && se != 0.0);
  const bool ul = pl != 0.0 || (use_secondary && sl != 0.0);
  const bool ud = pd != 0.0 || (use_secondary && sd != 0.0);
  for (std::uint32_t p = n; p-- > 0;) {
    const std::uint32_t c0 = m.choice_begin(p), c1 = m.choice_end(p);
    double best1 = 0.0, best2 = 0.0;
    std::uint32_t best = c0;
    for (std::uint32_t c = c0; c < c1; ++c) {
      double a1 = 0.0, a2 = 0.0;
      if (ue) {
        a1 += pe * energy[c];
        a2 += se * energy[c];
      }
      if (ul) {
        a1 += pl * loc[c];
        a2 += sl * loc[c];
      }
      if (ud) {
        a1 += pd * dur[c];
        a2 += sd * dur[c];
      }
      const std::uint32_t t1 = m.trans_end(c);
      if (use_secondary) {
        for (std::uint32_t t = m.trans_begin(c); t < t1; ++t) {
          a1 += tp[t] * v1[tt[t]];
          a2 += tp[t] * v2[tt[t]];
        }
      } else {
        for (std::uint32_t t = m.trans_begin(c); t < t1; ++t) a1 += tp[t] * v1[tt[t]];
      }
      if (c == c0) {
        best1 = a1;
        best2 = a2;
        continue;
      }
      const double tol = tie_tolerance * (1.0 + std::abs(best1));
      if (a1 < best1 - tol || (use_secondary && a1 <= best1 + tol && a2 < best2)) {
        best1 = a1;
        best2 = a2;
        best = c;
      }
    }
    // Reaching coll / targ is a reward of the state itself, counted once per visit.
    if (p == m.coll()) {
      best1 += primary[idx(Objective::p_coll)];
      best2 += secondary[idx(Objective::p_coll)];
    }
    if (p == m.targ()) {
      best1 -= primary[idx(Objective::p_targ)];
      best2 -= secondary[idx(Objective::p_targ)];
    }
    v1[p] = best1;
    v2[p] = best2;
    choice[p] = static_cast<std::uint8_t>(best - c0);
  }
  return v1[m.initial()];
}

}  // namespace tradeoff
