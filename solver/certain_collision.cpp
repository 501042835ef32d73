#include "solver/certain_collision.h"

#include <algorithm>
#include <vector>

namespace tradeoff {

std::optional<CertainCollision> certain_collision(const TriangularMdp& mdp) {
  if (!mdp.is_triangular()) return std::nullopt;
  // Transitions only go to larger indices (or self-loops of the sinks), so one forward sweep in
  // index order marks every state some schedule reaches with positive probability.
  std::vector<char> reached(mdp.state_count(), 0);
  reached[mdp.initial()] = 1;
  int furthest = 0;
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    if (!reached[s]) continue;
    const MdpState& st = mdp.state(s);
    if (st.kind == StateKind::targ || st.kind == StateKind::free) return std::nullopt;
    if (st.kind == StateKind::decision) furthest = std::max(furthest, st.i);
    for (const Choice& c : st.choices)
      for (const Transition& t : c.transitions)
        if (t.count > 0 || t.probability > 0.0) reached[t.target] = 1;
  }
  return CertainCollision{furthest};
}

}  // namespace tradeoff
