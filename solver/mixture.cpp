#include "solver/mixture.h"

#include <cmath>
#include <stdexcept>

#include "solver/compiled_mdp.h"
#include "solver/evaluator.h"

namespace tradeoff {

Policy mixture_policy(const TriangularMdp& mdp, const std::vector<std::vector<std::uint8_t>>& choices,
                      const std::vector<double>& weights) {
  if (choices.empty() || choices.size() != weights.size())
    throw std::invalid_argument("mixture_policy: one weight per schedule expected");
  double total = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0)) throw std::invalid_argument("mixture_policy: negative weight");
    total += w;
  }
  if (std::abs(total - 1.0) > 1e-9) throw std::invalid_argument("mixture_policy: weights must sum to 1");
  CompiledMdp m(mdp);
  std::vector<double> x(m.choice_count(), 0.0), flow;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    if (weights[k] == 0.0) continue;
    const std::vector<std::uint8_t> by_pos = to_positions(m, choices[k]);
    evaluate_deterministic(m, by_pos, &flow);
    for (std::uint32_t p = 0; p < m.state_count(); ++p)
      if (flow[p] != 0.0) x[m.choice_begin(p) + by_pos[p]] += weights[k] * flow[p];
  }
  return policy_from_compiled(m, mdp, probabilities_from_occupation(m, x));
}

}  // namespace tradeoff
