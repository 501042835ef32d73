#include "solver/compiled_mdp.h"

#include <cmath>
#include <string>

#include "common/input_error.h"

namespace tradeoff {
namespace {

[[noreturn]] void fail(StateId s, const std::string& problem) {
  throw InputError("MDP", 0, "state " + std::to_string(s), problem);
}

bool is_self_loop(const Choice& c, StateId s) {
  for (const Transition& t : c.transitions)
    if (t.target == s && t.probability > 0.0) return true;
  return false;
}

}  // namespace

CompiledMdp::CompiledMdp(const TriangularMdp& mdp) {
  const auto n = static_cast<std::uint32_t>(mdp.state_count());
  if (n == 0) throw InputError("MDP", 0, "states", "the MDP has no state");
  if (mdp.initial() >= n) throw InputError("MDP", 0, "initial", "initial state out of range");

  // Validate every choice; self-loops are allowed only as the whole of an absorbing choice.
  for (StateId s = 0; s < n; ++s) {
    const MdpState& st = mdp.state(s);
    if (st.choices.empty()) fail(s, "has no choice");
    if (st.choices.size() > 255) fail(s, "has more than 255 choices");
    for (const Choice& c : st.choices) {
      double p_sum = 0.0;
      for (const Transition& t : c.transitions) {
        if (t.target >= n) fail(s, "has a transition to unknown state " + std::to_string(t.target));
        if (!(t.probability >= 0.0) || !std::isfinite(t.probability))
          fail(s, "has a negative or non-finite probability");
        p_sum += t.probability;
      }
      if (std::abs(p_sum - 1.0) > 1e-9)
        fail(s, std::string("action ") + action_name(c.action) + ": probabilities sum to " +
                    std::to_string(p_sum));
      for (double r : {c.energy_j, c.energy_loc_j, c.duration_s})
        if (!std::isfinite(r)) fail(s, "has a non-finite reward");
      if (is_self_loop(c, s)) {
        for (const Transition& t : c.transitions)
          if (t.target != s && t.probability > 0.0)
            fail(s, "has a self-loop that is not absorbing (the solver needs an acyclic MDP)");
        if (c.energy_j != 0.0 || c.energy_loc_j != 0.0 || c.duration_s != 0.0)
          fail(s, "has an absorbing self-loop with a non-zero reward (its total is infinite)");
      }
    }
  }

  // Topological order. The triangular numbering is one already (transitions go to larger ids);
  // otherwise Kahn's algorithm, smallest id first, so the order is deterministic.
  bool identity = true;
  for (StateId s = 0; s < n && identity; ++s)
    for (const Choice& c : mdp.state(s).choices)
      if (!is_self_loop(c, s))
        for (const Transition& t : c.transitions)
          if (t.target <= s && t.probability > 0.0) identity = false;
  state_of_.resize(n);
  if (identity) {
    for (StateId s = 0; s < n; ++s) state_of_[s] = s;
  } else {
    std::vector<std::uint32_t> indegree(n, 0);
    for (StateId s = 0; s < n; ++s)
      for (const Choice& c : mdp.state(s).choices)
        if (!is_self_loop(c, s))
          for (const Transition& t : c.transitions)
            if (t.probability > 0.0) ++indegree[t.target];
    std::vector<StateId> ready;  // a min-heap would cost more than it buys; a stack is fine
    for (StateId s = n; s-- > 0;)
      if (indegree[s] == 0) ready.push_back(s);
    std::uint32_t k = 0;
    while (!ready.empty()) {
      StateId s = ready.back();
      ready.pop_back();
      state_of_[k++] = s;
      for (const Choice& c : mdp.state(s).choices)
        if (!is_self_loop(c, s))
          for (const Transition& t : c.transitions)
            if (t.probability > 0.0 && --indegree[t.target] == 0) ready.push_back(t.target);
    }
    if (k != n) {
      for (StateId s = 0; s < n; ++s)
        if (indegree[s] > 0) fail(s, "lies on a cycle (the solver needs an acyclic MDP)");
    }
  }
  position_of_.assign(n, 0);
  for (std::uint32_t p = 0; p < n; ++p) position_of_[state_of_[p]] = p;

  initial_ = position_of_[mdp.initial()];
  if (mdp.coll() < n) coll_ = position_of_[mdp.coll()];
  if (mdp.targ() < n) targ_ = position_of_[mdp.targ()];

  choice_begin_.reserve(n + 1);
  const std::size_t choices = mdp.choice_count();
  choice_state_.reserve(choices);
  trans_begin_.reserve(choices + 1);
  energy_j_.reserve(choices);
  energy_loc_j_.reserve(choices);
  duration_s_.reserve(choices);
  for (std::uint32_t p = 0; p < n; ++p) {
    const StateId s = state_of_[p];
    choice_begin_.push_back(static_cast<std::uint32_t>(choice_state_.size()));
    for (const Choice& c : mdp.state(s).choices) {
      choice_state_.push_back(p);
      trans_begin_.push_back(static_cast<std::uint32_t>(trans_target_.size()));
      if (!is_self_loop(c, s))
        for (const Transition& t : c.transitions)
          if (t.probability > 0.0) {
            trans_target_.push_back(position_of_[t.target]);
            trans_p_.push_back(t.probability);
          }
      energy_j_.push_back(c.energy_j);
      energy_loc_j_.push_back(c.energy_loc_j);
      duration_s_.push_back(c.duration_s);
    }
  }
  choice_begin_.push_back(static_cast<std::uint32_t>(choice_state_.size()));
  trans_begin_.push_back(static_cast<std::uint32_t>(trans_target_.size()));
}

}  // namespace tradeoff
