#include "exporters/state_formulas.h"

#include <ostream>

#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

std::string row_start(long i) { return std::to_string(i * (i + 1) / 2); }

// i in lo..hi, given row_start(lo) <= s < row_start(hi + 1).
std::string search(long lo, long hi) {
  if (lo == hi) return std::to_string(lo);
  const long mid = (lo + hi + 1) / 2;
  return "(s<" + row_start(mid) + " ? " + search(lo, mid - 1) + " : " + search(mid, hi) + ")";
}

// The first state after the triangle: COLL when the MDP numbers it so (always, for the MDPs the
// abstraction builds), else its index.
std::string triangle_end(const TriangularMdp& mdp) {
  const long end = static_cast<long>(mdp.waypoints() + 1) * (mdp.waypoints() + 2) / 2;
  return mdp.coll() == static_cast<StateId>(end) ? "COLL" : std::to_string(end);
}

}  // namespace

std::string waypoint_formula(const TriangularMdp& mdp) {
  return "s>=" + triangle_end(mdp) + " ? -1 : " + search(0, mdp.waypoints());
}

void write_state_formulas(const TriangularMdp& mdp, std::ostream& out) {
  if (mdp.is_triangular()) {
    out << "// Where a state is, so that properties name waypoints rather than values of s: wp is the\n"
           "// decision point i of s = s_i^j (waypoint i just reached), lastloc the waypoint j of the last\n"
           "// localization; both are -1 once the mission is over (COLL, TARG, FREE, SINK). \"At waypoint k\"\n"
           "// is wp=k, \"collision before waypoint k\" is P=? [ wp<k U \"coll\" ] (Pmax/Pmin in an MDP): a\n"
           "// collision on a step that starts before k (an sbo step spans several waypoints and counts\n"
           "// from where it starts).\n"
           "formula wp = " << waypoint_formula(mdp) << ";\n"
           "formula lastloc = wp<0 ? -1 : s - floor(wp*(wp+1)/2);\n\n"
           "// s_i^i: localized at the waypoint just reached (s_0^0, the start, included).\n"
           "label \"localized\" = wp>=0 & lastloc=wp;\n";
  }
  std::string done;
  for (StateId s : {mdp.coll(), mdp.targ(), mdp.free()})
    if (s < mdp.state_count()) done += (done.empty() ? "s=" : " | s=") + state_constant_name(mdp.state(s).kind);
  out << "// The mission is over: coll, targ or free.\n"
         "label \"done\" = " << (done.empty() ? "false" : done) << ";\n";
}

}  // namespace tradeoff::exporters
