#include "exporters/text_format.h"

#include <algorithm>
#include <charconv>
#include <system_error>

#include "abstraction/window_gap.h"
#include "common/one_line_text.h"

namespace tradeoff::exporters {

std::string format_double(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return std::to_string(value);
  return std::string(buf, end);
}

std::string format_probability(const TriangularMdp& mdp, const Transition& t) {
  if (mdp.is_triangular()) {
    if (t.count == mdp.particles()) return "1";
    return std::to_string(t.count) + "/" + std::to_string(mdp.particles());
  }
  return format_double(t.probability);
}

std::string state_name(const TriangularMdp& mdp, StateId s) {
  const MdpState& st = mdp.state(s);
  switch (st.kind) {
    case StateKind::coll: return "coll";
    case StateKind::targ: return "targ";
    case StateKind::free: return "free";
    case StateKind::decision: break;
  }
  if (mdp.is_triangular()) return mdp.state_label(s);
  return "state " + std::to_string(s);
}

std::string state_description(const TriangularMdp& mdp, StateId s) {
  const MdpState& st = mdp.state(s);
  switch (st.kind) {
    case StateKind::coll: return "collision (absorbing)";
    case StateKind::targ: return "mission over, target reached (absorbing)";
    case StateKind::free: return "mission over, target missed without collision (absorbing)";
    case StateKind::decision: break;
  }
  if (!mdp.is_triangular()) return s == mdp.initial() ? "initial state" : "";
  std::string d = "decision point " + std::to_string(st.i) + ", last localized at waypoint " +
                  std::to_string(st.j);
  if (mdp.modules() >= 2 && st.j >= 1) d += " by " + mdp.module_names().at(static_cast<std::size_t>(st.m));
  if (st.i == 0) d = "start, localized";
  if (st.i == mdp.waypoints()) d += " (last waypoint)";
  if (!st.built) d += "; not built (beyond the window), no transition reaches it";
  else if (st.reached == 0) d += "; reached by no particle";
  return d;
}

bool is_self_loop(const Choice& c, StateId s) {
  // A lone transition carries probability 1 (the MDP's invariants guarantee it).
  return c.transitions.size() == 1 && c.transitions[0].target == s;
}

std::string prism_action_name(const TriangularMdp& mdp, const Choice& c) {
  std::string label = mdp.action_label(c);
  for (char& ch : label)
    if (ch == ':') ch = '_';
  return label;
}

std::vector<std::string> action_labels(const TriangularMdp& mdp, const MdpState& st) {
  std::vector<std::string> labels;
  for (const Choice& c : st.choices) labels.push_back(prism_action_name(mdp, c));
  for (std::size_t a = 0; a < labels.size(); ++a)
    for (std::size_t b = a + 1; b < labels.size(); ++b)
      if (labels[a] == labels[b] && labels[a].find('_') == std::string::npos) {
        for (std::size_t k = 0; k < labels.size(); ++k) labels[k] += "_" + std::to_string(k);
        return labels;
      }
  return labels;
}

std::vector<std::string> provenance_lines(const TriangularMdp& mdp) {
  const MdpProvenance& p = mdp.provenance();
  std::vector<std::string> lines;
  // Names and versions come from the scenario or from an mdp.json read back: one line each, so
  // that no input can add a line to the model (docs/reliability.md).
  const std::string name = p.scenario_name.empty() ? "(unnamed)" : one_line_text(p.scenario_name);
  lines.push_back("scenario:    " + name +
                  (p.scenario_hash.empty() ? "" : "  (hash " + one_line_text(p.scenario_hash) + ")"));
  const std::string version = p.tool_version.empty() ? std::string(TRADEOFF_VERSION) : one_line_text(p.tool_version);
  if (mdp.is_triangular()) {
    lines.push_back("abstraction: N = " + std::to_string(mdp.particles()) +
                    " particles per state, seed " + std::to_string(p.seed) + ", tradeoff " +
                    version);
    lines.push_back("waypoints:   n = " + std::to_string(mdp.waypoints()) +
                    " (decision points i = 0..n)");
    if (is_bounded(mdp))
      lines.push_back("window:      " + window_label(one_line_text(p.window), p.window_epsilon) +
                      ": " + std::to_string(built_state_count(mdp) - 3) + " of " +
                      std::to_string(mdp.state_count() - 3) +
                      " decision states built; the off-law's survivors beyond it go to coll");
  } else {
    lines.push_back("model:       a general acyclic MDP (read from explicit files), tradeoff " +
                    version);
  }
  if (!p.law_duration_s.empty()) {
    std::string line = "law durations Delta t_1..n [s]:";
    for (double d : p.law_duration_s) {
      const std::string item = " " + format_double(d);
      if (line.size() + item.size() > 96) {
        lines.push_back(line);
        line = "   ";
      }
      line += item;
    }
    lines.push_back(line);
  }
  if (p.timeouts > 0)
    lines.push_back("timeouts:    " + std::to_string(p.timeouts) +
                    " particles ended an on-law at its timeout");
  lines.push_back("states:      " + std::to_string(mdp.state_count()) + ", state-action pairs: " +
                  std::to_string(mdp.choice_count()));
  return lines;
}

std::string state_constant_name(StateKind kind) {
  switch (kind) {
    case StateKind::coll: return "COLL";
    case StateKind::targ: return "TARG";
    case StateKind::free: return "FREE";
    case StateKind::decision: break;
  }
  return "";
}

std::string padded_action_label(const std::string& label) {
  std::string l = "[" + label + "]";
  l.resize(std::max<std::size_t>(l.size(), 6), ' ');
  return l;
}

}  // namespace tradeoff::exporters
