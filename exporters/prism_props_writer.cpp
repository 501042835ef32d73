#include "exporters/prism_props_writer.h"

#include <ostream>

#include "common/atomic_file.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

void provenance(const TriangularMdp& mdp, std::ostream& out) {
  for (const std::string& line : provenance_lines(mdp)) out << "//   " << line << "\n";
}

// Numbered properties: PRISM's -prop N counts properties in file order, so the comment shows N.
class PropList {
 public:
  explicit PropList(std::ostream& out) : out_(out) {}
  void add(const std::string& comment, const std::string& property) {
    out_ << "\n// " << ++n_ << ": " << comment << "\n" << property << "\n";
  }

 private:
  std::ostream& out_;
  int n_ = 0;
};

}  // namespace

bool mdp_has_durations(const TriangularMdp& mdp) {
  for (const MdpState& st : mdp.states())
    for (const Choice& c : st.choices)
      if (c.duration_s != 0.0) return true;
  return false;
}

int example_waypoint(const TriangularMdp& mdp) { return (mdp.waypoints() + 1) / 2; }

void write_prism_props(const TriangularMdp& mdp, std::ostream& out, const PropertyOptions& o) {
  const std::string pt = format_double(o.p_targ_min), pc = format_double(o.p_coll_max);
  out << "// PRISM properties for model.prism: open both in the PRISM GUI, or run\n"
         "//   prism model.prism model.props -prop N        (N = the number in the comment)\n";
  provenance(mdp, out);
  out << "// Objectives: E_energy = R{\"energy\"} [ C ] in J (E_duration = R{\"duration\"} in s),\n"
         "// P_targ = P [ F \"targ\" ], P_coll = P [ F \"coll\" ]. Multi-objective queries run on the\n"
         "// sparse engine (PRISM switches to it); Pareto curves take two objectives at most, so the\n"
         "// paper's 3-objective front is in model-games.props. R{..}min=? [ C ] alone is not\n"
         "// supported on MDPs: single reward objectives are written as multi(...) of one objective.\n";
  PropList p(out);
  p.add("Pareto curve, E_energy (min) vs P_targ (max); the GUI draws it",
        "multi(R{\"energy\"}min=? [ C ], Pmax=? [ F \"targ\" ])");
  p.add("Pareto curve, E_energy (min) vs P_coll (min)",
        "multi(R{\"energy\"}min=? [ C ], Pmin=? [ F \"coll\" ])");
  p.add("Pareto curve, P_targ (max) vs P_coll (min)",
        "multi(Pmax=? [ F \"targ\" ], Pmin=? [ F \"coll\" ])");
  p.add("minimum E_energy [J] with P_targ >= " + pt + " and P_coll <= " + pc +
            " (NaN: no schedule achieves both)",
        "multi(R{\"energy\"}min=? [ C ], P>=" + pt + " [ F \"targ\" ], P<=" + pc + " [ F \"coll\" ])");
  p.add("the same with the one-shot rewards; with -lp -exportadv its strategy uses the model's\n"
        "// state indices (P objectives give indices of a product model instead). model.prism only:\n"
        "// the explicit files have no SINK and no targ_r/coll_r, so -importmodel stops here with\n"
        "// \"Invalid reward structure index\"; use property 4 there",
        "multi(R{\"energy\"}min=? [ C ], R{\"targ_r\"}>=" + pt + " [ C ], R{\"coll_r\"}<=" + pc + " [ C ])");
  p.add("maximum P_targ", "Pmax=? [ F \"targ\" ]");
  p.add("minimum P_coll", "Pmin=? [ F \"coll\" ]");
  p.add("minimum E_energy [J], whatever the outcome", "multi(R{\"energy\"}min=? [ C ])");
  p.add("minimum expected localization energy E_energy_loc [J]", "multi(R{\"energy_loc\"}min=? [ C ])");
  if (o.duration_objective || mdp_has_durations(mdp)) {
    p.add("minimum E_duration [s]", "multi(R{\"duration\"}min=? [ C ])");
    p.add("Pareto curve, E_energy (min) vs E_duration (min)",
          "multi(R{\"energy\"}min=? [ C ], R{\"duration\"}min=? [ C ])");
    // PRISM refuses two min/max objectives together with P>= / P<= bounds, so the constrained
    // energy-duration trade-off is left to the 4-objective set of model-games.props.
  }
  if (mdp.is_triangular()) {
    // Waypoint properties over the state variable s, not model.prism's formulas, so that this file
    // also runs on the explicit import (which has no formulas): s < (the index of s_k^0) is wp<k,
    // the states before waypoint k, and s_k^k is "localized at waypoint k". A literal k, because an
    // undefined constant here would stop PRISM from running the whole file without -const.
    const int kw = example_waypoint(mdp);
    const std::string k = std::to_string(kw), first = std::to_string(mdp.decision_state(kw, 0));
    // s_k^k, or with K modules the K states s_k^{k,m}, consecutive.
    const StateId first_localized = mdp.decision_state(kw, kw, 0);
    const std::string localized = std::to_string(first_localized);
    const std::string last_localized = std::to_string(first_localized + static_cast<StateId>(mdp.modules()) - 1);
    const bool modular = mdp.modules() >= 2 && kw >= 1;
    p.add("largest probability of a collision before waypoint " + k + " (on a step that starts before it; s<" +
              first + " is model.prism's wp<" + k +
              ");\n// another k on model.prism: -pf 'const int k; Pmax=? [ wp<k U \"coll\" ]' -const k=1:" +
              std::to_string(mdp.waypoints()),
          "Pmax=? [ s<" + first + " U \"coll\" ]");
    p.add("smallest probability of a collision before waypoint " + k, "Pmin=? [ s<" + first + " U \"coll\" ]");
    if (modular)
      p.add("largest probability of being localized at waypoint " + k + " by any module (s=" + localized + ".." +
                last_localized + " are s_" + k + "^{" + k + ",m} for every module m, model.prism's wp=" + k +
                " & \"localized\")",
            "Pmax=? [ F s>=" + localized + " & s<=" + last_localized + " ]");
    else
      p.add("largest probability of being localized at waypoint " + k + " (s=" + localized + " is s_" + k + "^" + k +
                ", model.prism's wp=" + k + " & \"localized\")",
            "Pmax=? [ F s=" + localized + " ]");
  }
}

void write_games_props(const TriangularMdp& mdp, std::ostream& out, const PropertyOptions& o) {
  const std::string pt = format_double(o.p_targ_min), pc = format_double(o.p_coll_max);
  out << "// PRISM-games properties for model-games.prism. Pareto sets: run\n"
         "//   prism model-games.prism model-games.props -prop N -pareto -paretoepsilon 0\n"
         "// and read the block after \"Resulting Pareto set:\" ([...] vertices, r:[...] rays, values\n"
         "// in the order of the objectives in the property). With -pareto the bounds e, x, c, d are\n"
         "// ignored; without it a property asks whether those bounds are achievable.\n"
         "// P_targ and P_coll are the one-shot rewards \"targ_r\" and \"coll_r\" (PRISM-games does not\n"
         "// mix P and R objectives); E_energy in J, E_duration in s.\n";
  provenance(mdp, out);
  out << "\nconst double e = 0;  // bound on E_energy [J]\n"
         "const double x = 0;  // bound on P_targ (at least)\n"
         "const double c = 0;  // bound on P_coll (at most)\n";
  if (o.duration_objective) out << "const double d = 0;  // bound on E_duration [s]\n";
  PropList p(out);
  p.add("3-objective Pareto set: E_energy (min), P_targ (max), P_coll (min), the paper's front",
        "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"targ_r\"}>=x [ C ] & R{\"coll_r\"}<=c [ C ])");
  if (o.duration_objective)
    p.add("4-objective Pareto set: E_energy (min), E_duration (min), P_targ (max), P_coll (min),\n"
          "// the hardware case's front",
          "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"duration\"}<=d [ C ] & R{\"targ_r\"}>=x [ C ] & "
          "R{\"coll_r\"}<=c [ C ])");
  p.add("2-objective Pareto set: E_energy (min) vs P_targ (max)",
        "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"targ_r\"}>=x [ C ])");
  p.add("2-objective Pareto set: E_energy (min) vs P_coll (min)",
        "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"coll_r\"}<=c [ C ])");
  p.add("achievability (true/false, run without -pareto): P_targ >= " + pt + " and P_coll <= " + pc,
        "<<robot>> (R{\"targ_r\"}>=" + pt + " [ C ] & R{\"coll_r\"}<=" + pc + " [ C ])");
  p.add("single-objective check: maximum P_targ (equals property 6 of model.props)",
        "<<robot>> Pmax=? [ F \"targ\" ]");
}

void write_schedule_props(const TriangularMdp& mdp, std::ostream& out) {
  out << "// PRISM properties for a schedule-fixed model (model-sched.prism, a DTMC): run\n"
         "//   prism model-sched.prism model-sched.props -const sched=K    (K: a schedule of its header)\n";
  provenance(mdp, out);
  out << "// Under one schedule there is nothing to optimize: P=? and R=? give that schedule's values,\n"
         "// E_energy = R{\"energy\"}=? [ C ] in J, P_targ = P=? [ F \"targ\" ], P_coll = P=? [ F \"coll\" ].\n";
  PropList p(out);
  p.add("P_targ", "P=? [ F \"targ\" ]");
  p.add("P_coll", "P=? [ F \"coll\" ]");
  p.add("E_energy [J]", "R{\"energy\"}=? [ C ]");
  p.add("E_energy_loc [J]", "R{\"energy_loc\"}=? [ C ]");
  if (mdp_has_durations(mdp)) p.add("E_duration [s]", "R{\"duration\"}=? [ C ]");
  if (mdp.is_triangular()) {
    const std::string k = std::to_string(example_waypoint(mdp));
    p.add("probability of a collision before waypoint " + k + " (on a step that starts before it);\n// another k: edit it, "
          "or run -pf 'const int k; P=? [ wp<k U \"coll\" ]' -const k=1:" + std::to_string(mdp.waypoints()),
          "P=? [ wp<" + k + " U \"coll\" ]");
    p.add("probability of being localized at waypoint " + k, "P=? [ F (wp=" + k + " & \"localized\") ]");
  }
}

void write_prism_props(const TriangularMdp& mdp, const std::string& path, const PropertyOptions& o) {
  AtomicFile f(path);
  write_prism_props(mdp, f.stream(), o);
  f.commit();
}

void write_games_props(const TriangularMdp& mdp, const std::string& path, const PropertyOptions& o) {
  AtomicFile f(path);
  write_games_props(mdp, f.stream(), o);
  f.commit();
}

}  // namespace tradeoff::exporters
