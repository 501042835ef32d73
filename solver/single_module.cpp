#include "solver/single_module.h"

#include <algorithm>
#include <stdexcept>

namespace tradeoff {

TriangularMdp restricted_to_module(const TriangularMdp& mdp, int module) {
  if (module < 0 || module >= mdp.modules()) throw std::out_of_range("restricted_to_module: no such module");
  TriangularMdp out = mdp;
  for (StateId s = 0; s < out.state_count(); ++s) {
    std::vector<Choice>& choices = out.state(s).choices;
    choices.erase(std::remove_if(choices.begin(), choices.end(),
                                 [&](const Choice& c) {
                                   // Another module's diagonal keeps its on: it is reached by nothing.
                                   const bool own_diagonal = c.action == Action::on && out.state(s).i > 0;
                                   return (c.action == Action::on || c.action == Action::sbo) && c.module != module &&
                                          !own_diagonal;
                                 }),
                  choices.end());
  }
  return out;
}

}  // namespace tradeoff
