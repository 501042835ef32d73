#include "abstraction/triangular_mdp.h"

#include <stdexcept>

namespace tradeoff {

const char* action_name(Action a) {
  switch (a) {
    case Action::on: return "on";
    case Action::off: return "off";
    case Action::sbo: return "sbo";
    case Action::end: return "end";
    case Action::stay: return "stay";
  }
  return "?";
}

std::optional<Action> action_from_name(const std::string& name) {
  for (Action a : {Action::on, Action::off, Action::sbo, Action::end, Action::stay})
    if (name == action_name(a)) return a;
  return std::nullopt;
}

TriangularMdp::TriangularMdp(int n_waypoints, std::uint64_t particles)
    : n_(n_waypoints), particles_(particles) {
  if (n_waypoints < 1) throw std::invalid_argument("TriangularMdp needs at least one waypoint");
  if (particles == 0) throw std::invalid_argument("TriangularMdp needs at least one particle");
  states_.resize(triangle_size() + 3);
  for (int i = 0; i <= n_; ++i)
    for (int j = 0; j <= i; ++j) {
      MdpState& s = states_[decision_state(i, j)];
      s.kind = StateKind::decision;
      s.i = i;
      s.j = j;
    }
  coll_ = static_cast<StateId>(triangle_size());
  targ_ = coll_ + 1;
  free_ = coll_ + 2;
  const StateKind kinds[3] = {StateKind::coll, StateKind::targ, StateKind::free};
  for (int k = 0; k < 3; ++k) {
    MdpState& s = states_[coll_ + k];
    s.kind = kinds[k];
    s.i = -1;
    s.j = -1;
    s.choices.push_back(Choice{Action::stay, {Transition{coll_ + static_cast<StateId>(k), particles, 1.0}}});
  }
}

StateId TriangularMdp::decision_state(int i, int j) const {
  if (i < 0 || i > n_ || j < 0 || j > i) throw std::out_of_range("no state s_i^j for these i, j");
  return static_cast<StateId>(static_cast<std::size_t>(i) * static_cast<std::size_t>(i + 1) / 2 +
                              static_cast<std::size_t>(j));
}

std::size_t TriangularMdp::choice_count() const {
  std::size_t c = 0;
  for (const auto& s : states_) c += s.choices.size();
  return c;
}

TriangularMdp TriangularMdp::general(std::vector<MdpState> states, StateId initial_state) {
  TriangularMdp m;
  m.n_ = -1;
  m.particles_ = 0;
  m.states_ = std::move(states);
  m.initial_ = initial_state;
  const auto none = static_cast<StateId>(m.states_.size());
  m.coll_ = m.targ_ = m.free_ = none;
  for (StateId s = 0; s < m.states_.size(); ++s) {
    switch (m.states_[s].kind) {
      case StateKind::coll: m.coll_ = s; break;
      case StateKind::targ: m.targ_ = s; break;
      case StateKind::free: m.free_ = s; break;
      case StateKind::decision: break;
    }
  }
  return m;
}

std::string TriangularMdp::check() const {
  for (StateId s = 0; s < states_.size(); ++s) {
    const MdpState& st = states_[s];
    if (st.choices.empty()) return "state " + std::to_string(s) + " has no choice";
    for (const Choice& c : st.choices) {
      double p_sum = 0.0;
      std::uint64_t k_sum = 0;
      for (const Transition& t : c.transitions) {
        if (t.target >= states_.size())
          return "state " + std::to_string(s) + " has a transition to unknown state " +
                 std::to_string(t.target);
        p_sum += t.probability;
        k_sum += t.count;
      }
      if (is_triangular() && k_sum != particles_)
        return "state " + std::to_string(s) + " action " + action_name(c.action) +
               ": counts sum to " + std::to_string(k_sum) + ", not " + std::to_string(particles_);
      if (p_sum < 1.0 - 1e-9 || p_sum > 1.0 + 1e-9)
        return "state " + std::to_string(s) + " action " + action_name(c.action) +
               ": probabilities sum to " + std::to_string(p_sum);
    }
  }
  return "";
}

}  // namespace tradeoff
