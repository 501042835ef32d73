#include "solver/policy.h"

#include <stdexcept>

#include "solver/compiled_mdp.h"
#include "solver/evaluator.h"

namespace tradeoff {

Policy::Policy(const TriangularMdp& mdp) {
  begin_.reserve(mdp.state_count() + 1);
  std::uint32_t k = 0;
  for (const MdpState& s : mdp.states()) {
    begin_.push_back(k);
    k += static_cast<std::uint32_t>(s.choices.size());
  }
  begin_.push_back(k);
  p_.assign(k, 0.0);
}

Policy Policy::deterministic(const TriangularMdp& mdp, const std::vector<std::uint8_t>& choice) {
  if (choice.size() != mdp.state_count())
    throw std::invalid_argument("deterministic policy: one choice per state expected");
  Policy p(mdp);
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    if (choice[s] >= p.choice_count(s)) throw std::invalid_argument("deterministic policy: no such choice");
    p.set(s, choice[s], 1.0);
  }
  return p;
}

bool Policy::is_deterministic(StateId s) const {
  for (std::size_t k = 0; k < choice_count(s); ++k)
    if (probability(s, k) > 1.0 - 1e-12) return true;
  return false;
}

ObjectiveValues evaluate_policy(const TriangularMdp& mdp, const Policy& policy) {
  CompiledMdp m(mdp);
  return evaluate_randomized(m, compiled_probabilities(m, policy));
}

}  // namespace tradeoff
