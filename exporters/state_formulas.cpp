#include "exporters/state_formulas.h"

#include <ostream>

#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

// The index of s_i^0: i + K i(i-1)/2 (i(i+1)/2 with one module).
long row_start_of(long i, long k) { return i + k * i * (i - 1) / 2; }

// i in lo..hi, given row_start(lo) <= s < row_start(hi + 1).
std::string search(long lo, long hi, long k) {
  if (lo == hi) return std::to_string(lo);
  const long mid = (lo + hi + 1) / 2;
  return "(s<" + std::to_string(row_start_of(mid, k)) + " ? " + search(lo, mid - 1, k) + " : " + search(mid, hi, k) +
         ")";
}

// The first state after the triangle: COLL when the MDP numbers it so (always, for the MDPs the
// abstraction builds), else its index.
std::string triangle_end(const TriangularMdp& mdp) {
  const long end = row_start_of(mdp.waypoints() + 1, mdp.modules());
  return mdp.coll() == static_cast<StateId>(end) ? "COLL" : std::to_string(end);
}

}  // namespace

std::string waypoint_formula(const TriangularMdp& mdp) {
  return "s>=" + triangle_end(mdp) + " ? -1 : " + search(0, mdp.waypoints(), mdp.modules());
}

void write_state_formulas(const TriangularMdp& mdp, std::ostream& out) {
  if (mdp.is_triangular() && mdp.modules() >= 2) {
    const std::string k = std::to_string(mdp.modules());
    const std::string start = "(wp + " + k + "*floor(wp*(wp-1)/2))";  // the index of s_wp^0
    out << "// Where a state is, so that properties name waypoints and modules rather than values of s:\n"
           "// wp is the decision point i of s = s_i^{j,m} (waypoint i just reached), lastloc the waypoint j\n"
           "// of the last localization, lastmod the module m that made it (0.." << mdp.modules() - 1
        << ", -1 at s_i^0, where no\n"
           "// module has localized the robot yet); all are -1 once the mission is over (COLL, TARG, FREE,\n"
           "// SINK). \"At waypoint k\" is wp=k, \"collision before waypoint k\" is P=? [ wp<k U \"coll\" ] (Pmax/Pmin\n"
           "// in an MDP): a collision on a step that starts before k (an sbo step spans several waypoints\n"
           "// and counts from where it starts).\n"
           "formula wp = " << waypoint_formula(mdp) << ";\n"
           "formula lastloc = wp<0 ? -1 : (s=" << start << " ? 0 : floor((s-" << start << "-1)/" << k << ")+1);\n"
           "formula lastmod = wp<0 | lastloc=0 ? -1 : mod(s-" << start << "-1, " << k << ");\n\n"
           "// s_i^{i,m}: localized at the waypoint just reached (s_0^0, the start, included).\n"
           "label \"localized\" = wp>=0 & lastloc=wp;\n"
           "// Localized last by one module (its lastmod), at any waypoint j >= 1.\n";
    for (int m = 0; m < mdp.modules(); ++m)
      out << "label \"by_" << mdp.module_names()[static_cast<std::size_t>(m)] << "\" = lastmod=" << m << ";  // module "
          << m << ", " << mdp.module_names()[static_cast<std::size_t>(m)] << "\n";
  } else if (mdp.is_triangular()) {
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
