#include "solver/evaluator.h"

#include <stdexcept>

namespace tradeoff {
namespace {

// Adds the state's own contribution (reaching coll or targ) and its choice's rewards.
struct Accumulator {
  double p_targ = 0, p_coll = 0, energy_j = 0, energy_loc_j = 0, duration_s = 0;
  ObjectiveValues values() const { return {p_targ, p_coll, energy_j, energy_loc_j, duration_s}; }
};

}  // namespace

ObjectiveValues evaluate_deterministic(const CompiledMdp& m, const std::vector<std::uint8_t>& choice,
                                       std::vector<double>* state_flow) {
  const std::uint32_t n = m.state_count();
  std::vector<double> local;
  std::vector<double>& flow = state_flow ? *state_flow : local;
  flow.assign(n, 0.0);
  flow[m.initial()] = 1.0;
  Accumulator acc;
  for (std::uint32_t p = m.initial(); p < n; ++p) {
    const double f = flow[p];
    if (f == 0.0) continue;
    if (p == m.coll()) acc.p_coll += f;
    if (p == m.targ()) acc.p_targ += f;
    const std::uint32_t c = m.choice_begin(p) + choice[p];
    acc.energy_j += f * m.energy_j(c);
    acc.energy_loc_j += f * m.energy_loc_j(c);
    acc.duration_s += f * m.duration_s(c);
    for (std::uint32_t t = m.trans_begin(c); t < m.trans_end(c); ++t)
      flow[m.trans_target(t)] += f * m.trans_probability(t);
  }
  return acc.values();
}

ObjectiveValues evaluate_randomized(const CompiledMdp& m, const std::vector<double>& prob,
                                    std::vector<double>* occupation) {
  const std::uint32_t n = m.state_count();
  std::vector<double> flow(n, 0.0);
  if (occupation) occupation->assign(m.choice_count(), 0.0);
  flow[m.initial()] = 1.0;
  Accumulator acc;
  for (std::uint32_t p = m.initial(); p < n; ++p) {
    const double f = flow[p];
    if (f == 0.0) continue;
    if (p == m.coll()) acc.p_coll += f;
    if (p == m.targ()) acc.p_targ += f;
    for (std::uint32_t c = m.choice_begin(p); c < m.choice_end(p); ++c) {
      const double x = f * prob[c];
      if (x == 0.0) continue;
      if (occupation) (*occupation)[c] = x;
      acc.energy_j += x * m.energy_j(c);
      acc.energy_loc_j += x * m.energy_loc_j(c);
      acc.duration_s += x * m.duration_s(c);
      for (std::uint32_t t = m.trans_begin(c); t < m.trans_end(c); ++t)
        flow[m.trans_target(t)] += x * m.trans_probability(t);
    }
  }
  return acc.values();
}

std::vector<double> compiled_probabilities(const CompiledMdp& m, const Policy& policy) {
  if (policy.state_count() != m.state_count())
    throw std::invalid_argument("policy does not belong to this MDP (state count differs)");
  std::vector<double> prob(m.choice_count());
  for (std::uint32_t p = 0; p < m.state_count(); ++p) {
    const StateId s = m.state_of(p);
    const std::uint32_t k = m.choice_end(p) - m.choice_begin(p);
    if (policy.choice_count(s) != k)
      throw std::invalid_argument("policy does not belong to this MDP (choice count differs)");
    for (std::uint32_t i = 0; i < k; ++i) prob[m.choice_begin(p) + i] = policy.probability(s, i);
  }
  return prob;
}

Policy policy_from_compiled(const CompiledMdp& m, const TriangularMdp& mdp,
                            const std::vector<double>& prob) {
  Policy policy(mdp);
  for (std::uint32_t c = 0; c < m.choice_count(); ++c)
    policy.set(m.state_of(m.choice_state(c)), m.local_index(c), prob[c]);
  return policy;
}

std::vector<std::uint8_t> to_positions(const CompiledMdp& m, const std::vector<std::uint8_t>& by_state) {
  std::vector<std::uint8_t> out(m.state_count());
  for (std::uint32_t p = 0; p < m.state_count(); ++p) out[p] = by_state[m.state_of(p)];
  return out;
}

std::vector<std::uint8_t> to_states(const CompiledMdp& m, const std::vector<std::uint8_t>& by_position) {
  std::vector<std::uint8_t> out(m.state_count());
  for (std::uint32_t p = 0; p < m.state_count(); ++p) out[m.state_of(p)] = by_position[p];
  return out;
}

std::vector<double> probabilities_from_occupation(const CompiledMdp& m, const std::vector<double>& x) {
  std::vector<double> prob(m.choice_count(), 0.0);
  for (std::uint32_t p = 0; p < m.state_count(); ++p) {
    const std::uint32_t c0 = m.choice_begin(p), c1 = m.choice_end(p);
    double total = 0.0;
    for (std::uint32_t c = c0; c < c1; ++c) total += std::max(x[c], 0.0);
    if (total <= 0.0) {
      prob[c0] = 1.0;
      continue;
    }
    // LP solutions carry rounding noise (x ~ 1e-17 where 0 is meant); shares below 1e-12 of
    // the state's flow are dropped so the schedule reads as what it is.
    double kept = 0.0;
    for (std::uint32_t c = c0; c < c1; ++c) {
      const double share = std::max(x[c], 0.0) / total;
      if (share >= 1e-12) {
        prob[c] = share;
        kept += share;
      }
    }
    for (std::uint32_t c = c0; c < c1; ++c) prob[c] /= kept;
  }
  return prob;
}

}  // namespace tradeoff
