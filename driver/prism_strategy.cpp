#include "driver/prism_strategy.h"

#include <fmt/format.h>

#include "common/input_error.h"
#include "exporters/text_format.h"

namespace tradeoff {

PrismStrategy policy_from_adversary(const TriangularMdp& mdp, const AdversaryFile& adversary,
                                    const std::string& adversary_path, const StatesFile& states,
                                    const std::string& states_path) {
  if (states.values.size() != adversary.state_count) {
    throw InputError(adversary_path, 1, "header",
                     fmt::format("{} states, but the states file {} lists {}",
                                 adversary.state_count, states_path, states.values.size()));
  }
  if (!states.variable("s")) {
    throw InputError(states_path, 1, "s",
                     "no variable 's' (the state index of the exported model)");
  }
  auto distributions = action_distributions(adversary, adversary_path);
  PrismStrategy result;
  result.policy = Policy(mdp);
  std::vector<bool> given(mdp.state_count(), false);
  for (const auto& [prism_index, actions] : distributions) {
    long long s = states.integer(prism_index, "s", states_path);
    if (s == static_cast<long long>(mdp.state_count())) continue;  // SINK: only in the model
    if (s < 0 || s > static_cast<long long>(mdp.state_count())) {
      throw InputError(states_path, static_cast<int>(prism_index) + 2, "s",
                       fmt::format("state {} does not exist in the MDP ({} states)", s,
                                   mdp.state_count()));
    }
    const MdpState& state = mdp.state(static_cast<StateId>(s));
    for (const auto& [name, p] : actions) {
      std::size_t found = state.choices.size();
      for (std::size_t k = 0; k < state.choices.size(); ++k) {
        if (name == exporters::prism_action_name(mdp, state.choices[k])) {
          if (found != state.choices.size()) {
            throw InputError(adversary_path, 0, "action",
                             fmt::format("state {} offers action '{}' twice", s, name));
          }
          found = k;
        }
      }
      if (found == state.choices.size()) {
        throw InputError(adversary_path, 0, "action",
                         fmt::format("PRISM state {} (s={}) takes action '{}', which that MDP "
                                     "state does not offer",
                                     prism_index, s, name));
      }
      result.policy.set(static_cast<StateId>(s), found, p);
    }
    given[static_cast<std::size_t>(s)] = true;
    ++result.states_with_lines;
  }
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    if (!given[s] && !mdp.state(s).choices.empty()) {
      result.policy.set(s, 0, 1.0);
      ++result.states_filled;
    }
  }
  return result;
}

}  // namespace tradeoff
