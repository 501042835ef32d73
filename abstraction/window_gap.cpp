#include "abstraction/window_gap.h"

#include <algorithm>
#include <charconv>
#include <vector>

namespace tradeoff {
namespace {

double pruned_fraction(const TriangularMdp& mdp, const Choice& c) {
  return static_cast<double>(c.pruned) / static_cast<double>(mdp.particles());
}

}  // namespace

std::string window_label(const std::string& window, double epsilon) {
  if (window != "auto") return "K = " + window;
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, epsilon);  // shortest round trip
  return "auto (epsilon " + (ec == std::errc() ? std::string(buf, end) : std::to_string(epsilon)) + ")";
}

bool is_bounded(const TriangularMdp& mdp) {
  return std::any_of(mdp.states().begin(), mdp.states().end(), [](const MdpState& s) { return !s.built; });
}

std::size_t built_state_count(const TriangularMdp& mdp) {
  return static_cast<std::size_t>(
      std::count_if(mdp.states().begin(), mdp.states().end(), [](const MdpState& s) { return s.built; }));
}

std::size_t pruned_choice_count(const TriangularMdp& mdp) {
  std::size_t count = 0;
  for (const MdpState& s : mdp.states())
    for (const Choice& c : s.choices) count += c.pruned > 0 ? 1 : 0;
  return count;
}

// The triangle's transitions all go to larger state ids (TriangularMdp::check), so one sweep in
// id order carries the flow; an unbounded or general MDP has no pruned mass and is not swept.
double pruned_mass(const TriangularMdp& mdp, const std::function<double(StateId, std::size_t)>& probability) {
  if (!mdp.is_triangular() || pruned_choice_count(mdp) == 0) return 0.0;
  std::vector<double> flow(mdp.state_count(), 0.0);
  flow[mdp.initial()] = 1.0;
  double gap = 0.0;
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    if (flow[s] == 0.0 || st.kind != StateKind::decision) continue;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const double p = probability(s, k);
      if (p == 0.0) continue;
      const Choice& c = st.choices[k];
      gap += flow[s] * p * pruned_fraction(mdp, c);
      for (const Transition& t : c.transitions)
        if (t.target != s) flow[t.target] += flow[s] * p * t.probability;
    }
  }
  return gap;
}

double pruned_mass(const TriangularMdp& mdp, const std::vector<std::uint8_t>& choice_by_state) {
  return pruned_mass(mdp, [&](StateId s, std::size_t k) { return choice_by_state.at(s) == k ? 1.0 : 0.0; });
}

double worst_case_pruned_mass(const TriangularMdp& mdp) {
  if (!mdp.is_triangular() || pruned_choice_count(mdp) == 0) return 0.0;
  std::vector<double> worst(mdp.state_count(), 0.0);
  for (StateId s = static_cast<StateId>(mdp.state_count()); s-- > 0;) {
    const MdpState& st = mdp.state(s);
    if (st.kind != StateKind::decision) continue;
    double best = 0.0;
    for (const Choice& c : st.choices) {
      double v = pruned_fraction(mdp, c);
      for (const Transition& t : c.transitions) v += t.probability * worst[t.target];
      best = std::max(best, v);
    }
    worst[s] = best;
  }
  return worst[mdp.initial()];
}

}  // namespace tradeoff
