#include "solver/reference_schedules.h"

#include <stdexcept>

namespace tradeoff {
namespace {

// A wanted action, and the module it must switch on (-1: any module).
struct Wanted {
  Action action;
  int module;
};

int find_choice(const MdpState& s, const Wanted& w) {
  for (std::size_t k = 0; k < s.choices.size(); ++k)
    if (s.choices[k].action == w.action && (w.module < 0 || s.choices[k].module == w.module))
      return static_cast<int>(k);
  return -1;
}

// Picks the first of `preference` that the state offers, else its first choice.
std::vector<std::uint8_t> choose(const TriangularMdp& mdp, bool on, int module) {
  if (!mdp.is_triangular()) throw std::invalid_argument("sigma_on / sigma_off need a triangular MDP");
  if (module < 0 || module >= mdp.modules()) throw std::invalid_argument("sigma_on: no such module");
  std::vector<std::uint8_t> choice(mdp.state_count(), 0);
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    if (st.kind != StateKind::decision) continue;
    std::vector<Wanted> preference;
    if (st.i == mdp.waypoints())
      preference = {{Action::end, -1}};
    else if (on && st.i == st.j)  // s_i^{i,m} of another module (never reached) offers only its own on
      preference = {{Action::on, module}, {Action::on, -1}, {Action::off, -1}};
    else if (on)
      preference = {{Action::sbo, module}, {Action::off, -1}};
    else
      preference = {{Action::off, -1}};
    for (const Wanted& w : preference) {
      const int k = find_choice(st, w);
      if (k >= 0) {
        choice[s] = static_cast<std::uint8_t>(k);
        break;
      }
    }
  }
  return choice;
}

}  // namespace

std::vector<std::uint8_t> sigma_on_choices(const TriangularMdp& mdp, int module) { return choose(mdp, true, module); }
std::vector<std::uint8_t> sigma_off_choices(const TriangularMdp& mdp) { return choose(mdp, false, 0); }

std::string sigma_on_name(const TriangularMdp& mdp, int module) {
  if (mdp.modules() < 2) return "sigma_on";
  return "sigma_on:" + mdp.module_names().at(static_cast<std::size_t>(module));
}

}  // namespace tradeoff
