#include "exporters/dot_writer.h"

#include <ostream>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

std::string node_id(const TriangularMdp& mdp, StateId s) {
  switch (mdp.state(s).kind) {
    case StateKind::coll: return "coll";
    case StateKind::targ: return "targ";
    case StateKind::free: return "free";
    case StateKind::decision: break;
  }
  // Appended rather than "s" + ...: GCC 12 -O3 gives a false -Wrestrict on const char* + string&&.
  std::string id = "s";
  id += std::to_string(s);
  return id;
}

std::string node_label(const TriangularMdp& mdp, StateId s) {
  const MdpState& st = mdp.state(s);
  std::string label = st.kind != StateKind::decision || !mdp.is_triangular() ? "\"" : "<s<SUB>";
  if (st.kind != StateKind::decision) return label + node_id(mdp, s) + "\"";
  if (!mdp.is_triangular()) return label + std::to_string(s) + "\"";
  if (mdp.modules() >= 2 && st.j >= 1)  // s_i^{j,NAME}
    return label + std::to_string(st.i) + "</SUB><SUP>" + std::to_string(st.j) + "," +
           mdp.module_names().at(static_cast<std::size_t>(st.m)) + "</SUP>>";
  return label + std::to_string(st.i) + "</SUB><SUP>" + std::to_string(st.j) + "</SUP>>";
}

const char* edge_style(Action a) {
  switch (a) {
    case Action::on: return "color=\"#1f5fbf\"";
    case Action::off: return "color=\"#7f7f7f\", style=dashed";
    case Action::sbo: return "color=\"#d9822b\"";
    case Action::end: return "color=black";
    case Action::stay: return "color=black";
  }
  return "";
}

// Positions for neato -n (points): column i, row j; absorbing states in column n+1.
std::string position(double col, double row) {
  return "pos=\"" + format_double(col * 110.0) + "," + format_double(-row * 80.0) + "!\"";
}

void refuse_if_too_large(const TriangularMdp& mdp, const DotOptions& options, const std::string& name) {
  if (dot_too_large(mdp, options))
    throw InputError(name, 0, "--format dot",
                     "the MDP has " + std::to_string(mdp.state_count()) + " states, more than the " +
                         std::to_string(options.max_states) +
                         " a drawing stays readable with; pass --force to write it anyway");
}

}  // namespace

bool dot_too_large(const TriangularMdp& mdp, const DotOptions& options) {
  return !options.force && mdp.state_count() > options.max_states;
}

void write_dot(const TriangularMdp& mdp, std::ostream& out, const DotOptions& options,
               const std::string& name) {
  refuse_if_too_large(mdp, options, name);
  out << "// Graphviz drawing of the MDP: dot -Tsvg model.dot -o model.svg (or neato -n -Tsvg to\n"
         "// keep the triangle layout). Columns: decision point i; rows: last localized waypoint j.\n"
         "// Edges: blue on, grey dashed off, orange sbo (start, boot, on), black end/stay; red\n"
         "// dotted to coll. Labels: action and probability (k of N particles).\n";
  if (mdp.is_triangular() && mdp.modules() >= 2)
    out << "// Several localization modules: one row per module m for each j >= 1 (s_i^{j,m}), and the\n"
           "// actions name their module (on:NAME, sbo:NAME).\n";
  for (const std::string& line : provenance_lines(mdp)) out << "//   " << line << "\n";
  out << "digraph mdp {\n"
         "  rankdir=LR;\n"
         "  node [shape=circle, fontname=\"Helvetica\", fontsize=11];\n"
         "  edge [fontname=\"Helvetica\", fontsize=8];\n";
  if (mdp.is_triangular()) {
    // Row of s_i^{j,m} in its column: j with one module; 0 for s_i^0, then 1 + (j-1)K + m.
    const int k = mdp.modules();
    auto row_of = [k](int j, int m) { return j == 0 ? 0 : 1 + (j - 1) * k + m; };
    for (int i = 0; i <= mdp.waypoints(); ++i) {
      out << "  { rank=same;";
      for (int j = 0; j <= i; ++j)
        for (int m = 0; m < (j == 0 ? 1 : k); ++m) {
          const StateId s = mdp.decision_state(i, j, m);
          out << " " << node_id(mdp, s) << " [label=" << node_label(mdp, s) << ", " << position(i, row_of(j, m))
              << (mdp.state(s).reached == 0 ? ", style=dotted" : "") << "];";
        }
      out << " }\n";
    }
    out << "  { rank=same;";
    int row = 0;
    for (StateId s : {mdp.coll(), mdp.targ(), mdp.free()})
      out << " " << node_id(mdp, s) << " [label=" << node_label(mdp, s) << ", shape=doublecircle, "
          << position(mdp.waypoints() + 1, row++) << "];";
    out << " }\n";
    // Invisible edges keep j increasing downwards inside each column.
    for (int i = 1; i <= mdp.waypoints(); ++i)
      for (StateId s = mdp.decision_state(i, 0); s < mdp.decision_state(i, i, k - 1); ++s)
        out << "  " << node_id(mdp, s) << " -> " << node_id(mdp, s + 1) << " [style=invis];\n";
    out << "  coll -> targ -> free [style=invis];\n";
  } else {
    for (StateId s = 0; s < mdp.state_count(); ++s)
      out << "  " << node_id(mdp, s) << " [label=" << node_label(mdp, s)
          << (mdp.state(s).kind != StateKind::decision ? ", shape=doublecircle" : "") << "];\n";
  }
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    for (const Choice& c : st.choices)
      for (const Transition& t : c.transitions) {
        if (t.probability <= 0.0) continue;
        out << "  " << node_id(mdp, s) << " -> " << node_id(mdp, t.target) << " [label=\""
            << mdp.action_label(c) << " " << format_probability(mdp, t) << "\", ";
        if (t.target == mdp.coll() && s != mdp.coll())
          out << "color=\"#c0392b\", style=dotted";
        else
          out << edge_style(c.action);
        out << "];\n";
      }
  }
  out << "}\n";
}

void write_dot(const TriangularMdp& mdp, const std::string& path, const DotOptions& options) {
  refuse_if_too_large(mdp, options, path);  // before creating any file
  AtomicFile f(path);
  write_dot(mdp, f.stream(), options, path);
  f.commit();
}

}  // namespace tradeoff::exporters
