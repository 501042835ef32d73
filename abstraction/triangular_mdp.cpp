#include "abstraction/triangular_mdp.h"

#include <algorithm>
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

bool is_module_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!alpha(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return alpha(c) || (c >= '0' && c <= '9') || c == '_'; });
}

TriangularMdp::TriangularMdp(int n_waypoints, std::uint64_t particles, std::vector<std::string> module_names)
    : n_(n_waypoints),
      particles_(particles),
      modules_(module_names.empty() ? 1 : static_cast<int>(module_names.size())),
      module_names_(std::move(module_names)) {
  if (n_waypoints < 1) throw std::invalid_argument("TriangularMdp needs at least one waypoint");
  if (particles == 0) throw std::invalid_argument("TriangularMdp needs at least one particle");
  for (const std::string& name : module_names_)
    if (!is_module_name(name)) throw std::invalid_argument("a module name must be an identifier: " + name);
  states_.resize(triangle_size() + 3);
  for (int i = 0; i <= n_; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : modules_); ++m) {
        MdpState& s = states_[decision_state(i, j, m)];
        s.kind = StateKind::decision;
        s.i = i;
        s.j = j;
        s.m = m;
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

StateId TriangularMdp::decision_state(int i, int j, int m) const {
  if (i < 0 || i > n_ || j < 0 || j > i) throw std::out_of_range("no state s_i^j for these i, j");
  if (m < 0 || m >= modules_ || (j == 0 && m != 0)) throw std::out_of_range("no state s_i^{j,m} for this module");
  const std::size_t within = j == 0 ? 0
                                    : 1 + static_cast<std::size_t>(j - 1) * static_cast<std::size_t>(modules_) +
                                          static_cast<std::size_t>(m);
  return static_cast<StateId>(row_offset(i) + within);
}

std::string TriangularMdp::action_label(const Choice& c) const {
  const char* name = action_name(c.action);
  if (modules_ < 2 || (c.action != Action::on && c.action != Action::sbo)) return name;
  if (c.module < 0 || c.module >= modules_) return std::string(name) + ":?";
  return std::string(name) + ":" + module_names_[static_cast<std::size_t>(c.module)];
}

std::optional<std::pair<Action, int>> TriangularMdp::parse_action_label(const std::string& label) const {
  const std::size_t colon = label.find(':');
  const auto a = action_from_name(label.substr(0, colon));
  if (!a) return std::nullopt;
  const bool modular = *a == Action::on || *a == Action::sbo;
  if (colon == std::string::npos) {
    if (modular && modules_ >= 2) return std::nullopt;  // which module?
    return std::pair{*a, 0};
  }
  if (!modular || modules_ < 2) return std::nullopt;
  const std::string module = label.substr(colon + 1);
  for (int m = 0; m < modules_; ++m)
    if (module_names_[static_cast<std::size_t>(m)] == module) return std::pair{*a, m};
  return std::nullopt;
}

std::string TriangularMdp::state_label(StateId s) const {
  const MdpState& st = states_.at(s);
  switch (st.kind) {
    case StateKind::coll: return "coll";
    case StateKind::targ: return "targ";
    case StateKind::free: return "free";
    case StateKind::decision: break;
  }
  if (!is_triangular()) return "state " + std::to_string(s);
  std::string label = "s_" + std::to_string(st.i) + "^" + std::to_string(st.j);
  if (modules_ >= 2 && st.j >= 1) label += "," + module_names_.at(static_cast<std::size_t>(st.m));
  return label;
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
        return "state " + std::to_string(s) + " action " + action_label(c) +
               ": counts sum to " + std::to_string(k_sum) + ", not " + std::to_string(particles_);
      if (p_sum < 1.0 - 1e-9 || p_sum > 1.0 + 1e-9)
        return "state " + std::to_string(s) + " action " + action_label(c) +
               ": probabilities sum to " + std::to_string(p_sum);
    }
  }
  return "";
}

}  // namespace tradeoff

namespace tradeoff {
namespace {

std::string state_name(const TriangularMdp& m, StateId s) { return m.state_label(s); }

std::optional<MdpDefect> reward_defect(const Choice& c, StateId s, int k, bool must_be_zero) {
  const std::pair<const char*, double> rewards[] = {
      {"energy_j", c.energy_j}, {"energy_loc_j", c.energy_loc_j}, {"duration_s", c.duration_s}};
  for (const auto& [name, v] : rewards) {
    if (!(v >= 0.0)) return MdpDefect{s, k, -1, std::string(name) + " is negative; expected a cost >= 0"};
    if (v > kMaxRewardMagnitude)
      return MdpDefect{s, k, -1, std::string(name) + " is above 10^12; expected a cost of at most 10^12"};
    if (must_be_zero && v != 0.0)
      return MdpDefect{s, k, -1, std::string(name) + " is not 0; expected no cost on " + action_name(c.action)};
  }
  return std::nullopt;
}

// Actions a state of the triangle offers (docs/semantics.md): names for the messages.
std::string offered_text(const TriangularMdp& m, const std::vector<Choice>& choices) {
  std::string out;
  for (const Choice& c : choices) out += std::string(out.empty() ? "" : ", ") + m.action_label(c);
  return out.empty() ? "none" : out;
}

std::optional<MdpDefect> triangular_defect(const TriangularMdp& m) {
  const int n = m.waypoints(), modules = m.modules();
  // The waypoint sbo:module at decision point i boots to, once seen (-1 before).
  std::vector<int> sbo_target(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(modules), -1);
  for (StateId s = 0; s < m.state_count(); ++s) {
    const MdpState& st = m.state(s);
    const std::string where = state_name(m, s);
    if (st.reached > m.particles())
      return MdpDefect{s, -1, -1, "reached " + std::to_string(st.reached) + " exceeds the particle count " +
                                      std::to_string(m.particles())};
    if (st.kind != StateKind::decision) {
      if (st.choices.size() != 1 || st.choices[0].action != Action::stay)
        return MdpDefect{s, -1, -1, where + " is absorbing: expected exactly one choice, stay, found " +
                                        offered_text(m, st.choices)};
      const Choice& c = st.choices[0];
      if (c.transitions.size() != 1 || c.transitions[0].target != s)
        return MdpDefect{s, 0, -1, where + " is absorbing: expected stay to loop back to it with probability 1"};
      if (auto d = reward_defect(c, s, 0, true)) return d;
      continue;
    }
    if (!st.built && st.reached != 0)
      return MdpDefect{s, -1, -1, where + " is not built (beyond the window) but reached " +
                                      std::to_string(st.reached) + " particles; expected 0"};
    // Which actions this place of the triangle offers (docs/semantics.md): at s_i^i on with the
    // module that localized it (with every module at s_0^0) and off; at s_i^j, j < i, off and sbo
    // with every module; end at the last decision point. A localized state offers no sbo: with
    // it two copies of one module would make a richer MDP than the module alone.
    const int i = st.i, j = st.j;
    std::vector<Choice> allowed;  // action and module only
    auto allow = [&](Action a, int module) {
      Choice c;
      c.action = a;
      c.module = module;
      allowed.push_back(c);
    };
    if (i == n) {
      allow(Action::end, 0);
    } else {
      if (i == j)
        for (int k = 0; k < modules; ++k)
          if (i == 0 || k == st.m) allow(Action::on, k);
      allow(Action::off, 0);
      if (i != j)
        for (int k = 0; k < modules; ++k) allow(Action::sbo, k);
    }
    auto same = [](const Choice& a, const Choice& b) { return a.action == b.action && a.module == b.module; };
    std::vector<bool> seen(allowed.size(), false);
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const Choice& c = st.choices[k];
      const int ck = static_cast<int>(k);
      const auto at = std::find_if(allowed.begin(), allowed.end(), [&](const Choice& a) { return same(a, c); });
      if (at == allowed.end()) {
        const char* why = i == n ? "the last decision point offers only end"
                        : i == j ? (modules > 1 ? "a localized state offers on with the module that localized it, and off"
                                                : "a localized state offers on and off")
                                 : "a state not localized at its own waypoint offers off and sbo: on needs a boot first";
        return MdpDefect{s, ck, -1, "action " + m.action_label(c) + " is not offered at " + where + " (" + why +
                                        "); expected one of " + offered_text(m, allowed)};
      }
      const auto slot = static_cast<std::size_t>(at - allowed.begin());
      if (seen[slot]) return MdpDefect{s, ck, -1, "a second " + m.action_label(c) + " choice at " + where};
      seen[slot] = true;
      if (auto d = reward_defect(c, s, ck, c.action == Action::end || st.reached == 0)) return d;
      if (c.pruned > 0) {
        std::uint64_t to_coll = 0;
        for (const Transition& t : c.transitions)
          if (t.target == m.coll()) to_coll = t.count;
        if (c.action != Action::off || st.reached == 0 || i == n ||
            m.state(m.decision_state(i + 1, j, st.m)).built)
          return MdpDefect{s, ck, -1, "pruned particles on " + m.action_label(c) + " at " + where +
                                          "; expected them only on the off choice of a built state whose "
                                          "successor s_i+1^j is not built (beyond the window)"};
        if (c.pruned > to_coll)
          return MdpDefect{s, ck, -1, "pruned " + std::to_string(c.pruned) + " exceeds the " + std::to_string(to_coll) +
                                          " particles the choice sends to coll"};
      }
      // Where this action can go.
      std::vector<StateId> targets;
      if (st.reached == 0) {
        targets = {m.coll()};
      } else if (c.action == Action::end) {
        targets = {m.targ(), m.free()};
      } else if (c.action == Action::on) {
        targets = {m.decision_state(i + 1, i + 1, c.module), m.coll()};
      } else if (c.action == Action::off) {
        targets = {m.decision_state(i + 1, j, st.m), m.coll()};
      } else {  // sbo: to s_k^k of its module for one k > i, the same for every j at this i
        targets = {m.coll()};
        for (const Transition& t : c.transitions) {
          if (t.target >= m.state_count()) break;
          const MdpState& to = m.state(t.target);
          if (to.kind == StateKind::decision && to.i == to.j && to.i > i && to.m == c.module) {
            int& want = sbo_target[static_cast<std::size_t>(i) * static_cast<std::size_t>(modules) +
                                   static_cast<std::size_t>(c.module)];
            if (want >= 0 && want != to.i)
              return MdpDefect{s, ck, -1, m.action_label(c) + " at " + where + " goes to " + state_name(m, t.target) +
                                              ", the " + m.action_label(c) + " of another state at decision point " +
                                              std::to_string(i) + " to s_" + std::to_string(want) + "^" +
                                              std::to_string(want) + " (the boot ends at the same waypoint for every j)"};
            want = to.i;
            targets.push_back(t.target);
            break;
          }
        }
      }
      for (std::size_t t = 0; t < c.transitions.size(); ++t) {
        const StateId to = c.transitions[t].target;
        const int ct = static_cast<int>(t);
        if (to < m.state_count() && !m.state(to).built)
          return MdpDefect{s, ck, ct, m.action_label(c) + " at " + where + " goes to " + state_name(m, to) +
                                          ", which is not built (beyond the window); expected " +
                                          "that mass in coll, counted as pruned"};
        if (std::find(targets.begin(), targets.end(), to) == targets.end()) {
          std::string list;
          for (StateId a : targets) list += std::string(list.empty() ? "" : " or ") + state_name(m, a);
          return MdpDefect{s, ck, ct, m.action_label(c) + " at " + where + " goes to " +
                                          (to < m.state_count() ? state_name(m, to) : "state " + std::to_string(to)) +
                                          "; expected " + list +
                                          (st.reached == 0 ? " (the state is unreachable: reached 0)" : "")};
        }
        for (std::size_t u = 0; u < t; ++u)
          if (c.transitions[u].target == to)
            return MdpDefect{s, ck, ct, "target " + state_name(m, to) + " listed twice"};
      }
    }
    for (std::size_t a = 0; a < allowed.size(); ++a) {
      if (seen[a] || allowed[a].action == Action::sbo) continue;
      return MdpDefect{s, -1, -1, where + " offers " + offered_text(m, st.choices) + "; expected " +
                                      (i == n   ? std::string("end")
                                       : i == j ? (modules > 1 ? offered_text(m, allowed) : std::string("on and off"))
                                                : std::string("off (and sbo where the boot fits)"))};
    }
  }
  return std::nullopt;
}

std::optional<MdpDefect> general_defect(const TriangularMdp& m) {
  const StateId count = static_cast<StateId>(m.state_count());
  for (StateId s = 0; s < count; ++s) {
    const MdpState& st = m.state(s);
    // coll/targ/free are reachability targets here and may lead on (PRISM's export of our model
    // sends them to the sink of one-shot rewards); a self-loop is the one choice of a sink.
    const bool sink = st.choices.size() == 1 && st.choices[0].transitions.size() == 1 &&
                      st.choices[0].transitions[0].target == s;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const Choice& c = st.choices[k];
      if (auto d = reward_defect(c, s, static_cast<int>(k), sink)) return d;
      for (std::size_t t = 0; t < c.transitions.size(); ++t)
        if (c.transitions[t].target == s && !sink)
          return MdpDefect{s, static_cast<int>(k), static_cast<int>(t),
                           "a self-loop at " + state_name(m, s) +
                               "; expected self-loops only as the one choice of an absorbing state"};
    }
  }
  // No cycle (self-loops of absorbing states aside): iterative depth-first search.
  std::vector<std::uint8_t> mark(count, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<std::pair<StateId, std::size_t>> stack;  // (state, next edge), edges flattened
  auto edge = [&](StateId s, std::size_t e, StateId* to) {
    for (const Choice& c : m.state(s).choices) {
      if (e < c.transitions.size()) {
        *to = c.transitions[e].target;
        return true;
      }
      e -= c.transitions.size();
    }
    return false;
  };
  for (StateId root = 0; root < count; ++root) {
    if (mark[root]) continue;
    stack.push_back({root, 0});
    mark[root] = 1;
    while (!stack.empty()) {
      auto& [s, e] = stack.back();
      StateId to = 0;
      if (!edge(s, e++, &to)) {
        mark[s] = 2;
        stack.pop_back();
        continue;
      }
      if (to == s || to >= count) continue;
      if (mark[to] == 1)
        return MdpDefect{s, -1, -1, "a cycle through " + state_name(m, s) + " and " + state_name(m, to) +
                                        "; expected an acyclic MDP"};
      if (mark[to] == 0) {
        mark[to] = 1;
        stack.push_back({to, 0});
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<MdpDefect> TriangularMdp::structure_defect() const {
  return is_triangular() ? triangular_defect(*this) : general_defect(*this);
}

}  // namespace tradeoff
