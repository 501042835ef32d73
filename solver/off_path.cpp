#include "solver/off_path.h"

namespace tradeoff {

std::vector<bool> states_reached(const TriangularMdp& mdp, const Policy& policy) {
  std::vector<bool> reached(mdp.state_count(), false);
  std::vector<StateId> stack = {mdp.initial()};
  reached[mdp.initial()] = true;
  while (!stack.empty()) {
    const StateId s = stack.back();
    stack.pop_back();
    const MdpState& state = mdp.state(s);
    for (std::size_t k = 0; k < state.choices.size(); ++k) {
      if (!(policy.probability(s, k) > 0.0)) continue;
      for (const Transition& t : state.choices[k].transitions) {
        if (t.probability > 0.0 && !reached[t.target]) {
          reached[t.target] = true;
          stack.push_back(t.target);
        }
      }
    }
  }
  return reached;
}

Policy with_canonical_off_path(const TriangularMdp& mdp, const Policy& policy) {
  const std::vector<bool> reached = states_reached(mdp, policy);
  Policy out = policy;
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& state = mdp.state(s);
    if (reached[s] || state.kind != StateKind::decision || state.choices.empty()) continue;
    for (std::size_t k = 0; k < state.choices.size(); ++k) out.set(s, k, k == 0 ? 1.0 : 0.0);
  }
  return out;
}

}  // namespace tradeoff
