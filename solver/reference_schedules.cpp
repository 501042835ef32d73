#include "solver/reference_schedules.h"

#include <stdexcept>

namespace tradeoff {
namespace {

int find_action(const MdpState& s, Action a) {
  for (std::size_t k = 0; k < s.choices.size(); ++k)
    if (s.choices[k].action == a) return static_cast<int>(k);
  return -1;
}

// Picks the first of `preference` that the state offers, else its first choice.
std::vector<std::uint8_t> choose(const TriangularMdp& mdp, bool on) {
  if (!mdp.is_triangular()) throw std::invalid_argument("sigma_on / sigma_off need a triangular MDP");
  std::vector<std::uint8_t> choice(mdp.state_count(), 0);
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    if (st.kind != StateKind::decision) continue;
    std::vector<Action> preference;
    if (st.i == mdp.waypoints())
      preference = {Action::end};
    else if (on && st.i == st.j)
      preference = {Action::on, Action::off};
    else if (on)
      preference = {Action::sbo, Action::off};
    else
      preference = {Action::off};
    for (Action a : preference) {
      const int k = find_action(st, a);
      if (k >= 0) {
        choice[s] = static_cast<std::uint8_t>(k);
        break;
      }
    }
  }
  return choice;
}

}  // namespace

std::vector<std::uint8_t> sigma_on_choices(const TriangularMdp& mdp) { return choose(mdp, true); }
std::vector<std::uint8_t> sigma_off_choices(const TriangularMdp& mdp) { return choose(mdp, false); }

}  // namespace tradeoff
