#include "exporters/prism_model_writer.h"

#include <algorithm>
#include <ostream>
#include <set>

#include "abstraction/window_gap.h"
#include "common/atomic_file.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

bool is_absorbing_kind(StateKind k) { return k != StateKind::decision; }

class ModelWriter {
 public:
  ModelWriter(const TriangularMdp& mdp, std::ostream& out, PrismModelType type)
      : mdp_(mdp), out_(out), type_(type), sink_(prism_model_has_sink(mdp)),
        sink_index_(static_cast<StateId>(mdp.state_count())) {}

  void write() {
    header();
    out_ << (type_ == PrismModelType::mdp ? "mdp" : "smg") << "\n\n";
    constants();
    if (type_ == PrismModelType::smg) player();
    module();
    labels();
    rewards();
  }

 private:
  std::string value(StateId s) const {
    if (sink_ && s == sink_index_) return "SINK";
    const std::string c = state_constant_name(mdp_.state(s).kind);
    return c.empty() ? std::to_string(s) : c;
  }

  void header() {
    out_ << "// " << (type_ == PrismModelType::mdp ? "PRISM MDP" : "PRISM-games SMG (one player)")
         << " of the localization schedule: resource-performance trade-off analysis.\n";
    for (const std::string& line : provenance_lines(mdp_)) out_ << "//   " << line << "\n";
    out_ << "//\n";
    if (mdp_.is_triangular()) {
      out_ << "// States (variable s): s = i(i+1)/2 + j is s_i^j, \"at decision point i (waypoint i\n"
              "// reached), last localized at waypoint j\", 0 <= j <= i <= n; then COLL, TARG and FREE,\n"
              "// absorbing in the MDP. s is the state index of tradeoff's MDP; PRISM numbers only the\n"
              "// reachable states (in order of s), so map its indices through -exportstates.\n";
    } else {
      out_ << "// States (variable s): the states of the imported model, in its order.\n";
    }
    if (sink_) {
      out_ << "// SINK is not part of the MDP: each absorbing state takes one [stay] step into it, so\n"
              "// the one-shot rewards \"targ_r\" and \"coll_r\" count reaching targ and coll exactly once\n"
              "// (their totals equal P_targ and P_coll). The explicit files carry the MDP without SINK.\n";
    }
    if (mdp_.is_triangular()) {
      out_ << "// Actions: [on] next law with localization on, [off] next law on odometry only,\n"
              "// [sbo] start, boot and switch localization on over the next laws, [end] finish at the\n"
              "// last waypoint (to TARG or FREE), [stay] absorbing.\n"
              "// Probabilities are k/N: k of the N particles leaving a state arrive in the next one.\n";
    }
    if (type_ == PrismModelType::smg)
      out_ << "// One player, \"robot\", owns every action: the game is the MDP, written for\n"
              "// PRISM-games' n-objective Pareto sets (model-games.props).\n";
    out_ << "\n";
  }

  void constants() {
    bool any = false;
    for (StateId s = 0; s < mdp_.state_count(); ++s) {
      const MdpState& st = mdp_.state(s);
      if (!is_absorbing_kind(st.kind)) continue;
      out_ << "const int " << state_constant_name(st.kind) << " = " << s << ";  // "
           << state_description(mdp_, s) << "\n";
      any = true;
    }
    if (sink_)
      out_ << "const int SINK = " << sink_index_
           << ";  // after coll, targ or free; not part of the MDP (see above)\n";
    if (any || sink_) out_ << "\n";
  }

  void player() {
    // Only labels that occur may be listed; fixed order first, then any others sorted.
    std::set<std::string> used;
    for (const MdpState& st : mdp_.states())
      for (const std::string& l : action_labels(st)) used.insert(l);
    if (sink_) used.insert("stay");
    std::string list = "mission";
    for (const char* a : {"on", "off", "sbo", "end", "stay"})
      if (used.erase(a)) list += std::string(", [") + a + "]";
    for (const std::string& a : used) list += ", [" + a + "]";
    out_ << "player robot\n  " << list << "\nendplayer\n\n";
  }

  void module() {
    const std::string top = sink_ ? "SINK" : std::to_string(mdp_.state_count() - 1);
    out_ << "module mission\n";
    out_ << "  s : [0.." << top << "] init " << mdp_.initial() << ";\n";
    if (is_bounded(mdp_))
      out_ << "  // The states beyond the window (see the header) are not listed: no transition reaches\n"
              "  // them, and PRISM builds only what init reaches.\n";
    for (StateId s = 0; s < mdp_.state_count(); ++s) {
      const MdpState& st = mdp_.state(s);
      if (!st.built) continue;
      out_ << "\n  // s=" << s << "  " << state_name(mdp_, s);
      const std::string d = state_description(mdp_, s);
      if (!d.empty()) out_ << ": " << d;
      out_ << "\n";
      const std::vector<std::string> labels = action_labels(st);
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        const Choice& ch = st.choices[c];
        out_ << "  " << padded_action_label(labels[c]) << " s=" << value(s) << " -> ";
        if (sink_ && is_absorbing_kind(st.kind) && is_self_loop(ch, s)) {
          out_ << "(s'=SINK);\n";
          continue;
        }
        bool first = true;
        std::string names;  // decision-state targets by name, so a reader need not decode s
        for (const Transition& t : ch.transitions) {
          if (t.probability <= 0.0) continue;  // zero-count entries carry nothing
          if (!first) out_ << " + ";
          first = false;
          out_ << format_probability(mdp_, t) << " : (s'=" << value(t.target) << ")";
          if (mdp_.is_triangular() && mdp_.state(t.target).kind == StateKind::decision)
            names += (names.empty() ? "  // to " : ", ") + state_name(mdp_, t.target);
        }
        out_ << ";" << names << "\n";
      }
    }
    if (sink_) {
      out_ << "\n  // s=" << sink_index_ << "  SINK: not part of the MDP\n";
      out_ << "  [stay] s=SINK -> true;\n";
    }
    out_ << "endmodule\n\n";
  }

  void labels() {
    for (StateKind k : {StateKind::coll, StateKind::targ, StateKind::free}) {
      const StateId s = k == StateKind::coll ? mdp_.coll() : k == StateKind::targ ? mdp_.targ() : mdp_.free();
      const std::string name = k == StateKind::coll ? "coll" : k == StateKind::targ ? "targ" : "free";
      out_ << "label \"" << name << "\" = ";
      if (s < mdp_.state_count())
        out_ << "s=" << state_constant_name(k) << ";\n";
      else
        out_ << "false;  // this MDP has no " << name << " state\n";
    }
    out_ << "\n";
  }

  void reward(const char* name, const char* comment, double Choice::*field) {
    out_ << "// " << comment << "\n";
    out_ << "rewards \"" << name << "\"\n";
    for (StateId s = 0; s < mdp_.state_count(); ++s) {
      const MdpState& st = mdp_.state(s);
      const std::vector<std::string> labels = action_labels(st);
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        const double v = st.choices[c].*field;
        if (v == 0.0) continue;
        out_ << "  " << padded_action_label(labels[c]) << " s=" << value(s) << " : " << format_double(v) << ";\n";
      }
    }
    out_ << "endrewards\n\n";
  }

  void one_shot(const char* name, StateId s, const char* what) {
    out_ << "// 1 on the single step out of " << what
         << ": the expected total is the probability of reaching it.\n";
    out_ << "rewards \"" << name << "\"\n";
    if (s < mdp_.state_count()) {
      const MdpState& st = mdp_.state(s);
      const std::vector<std::string> labels = action_labels(st);
      for (std::size_t c = 0; c < st.choices.size(); ++c)
        out_ << "  [" << labels[c] << "] s=" << value(s) << " : 1;\n";
    }
    out_ << "endrewards\n\n";
  }

  void rewards() {
    reward("energy",
           "Expected energy [J] per state-action pair (base power and localization), averaged over\n"
           "// the N particles leaving the state until the next decision point or their collision.",
           &Choice::energy_j);
    reward("energy_loc", "Expected energy of the localization module alone [J] (eq. (eloc)).",
           &Choice::energy_loc_j);
    reward("duration", "Expected duration [s] until the next decision point or the collision.",
           &Choice::duration_s);
    one_shot("targ_r", mdp_.targ(), "targ");
    one_shot("coll_r", mdp_.coll(), "coll");
  }

  const TriangularMdp& mdp_;
  std::ostream& out_;
  PrismModelType type_;
  bool sink_;
  StateId sink_index_;
};

}  // namespace

bool prism_model_has_sink(const TriangularMdp& mdp) {
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    if (st.kind == StateKind::decision) continue;
    for (const Choice& c : st.choices)
      if (is_self_loop(c, s)) return true;
  }
  return false;
}

void write_prism_model(const TriangularMdp& mdp, std::ostream& out, PrismModelType type) {
  ModelWriter(mdp, out, type).write();
}

void write_prism_model(const TriangularMdp& mdp, const std::string& path, PrismModelType type) {
  AtomicFile f(path);
  write_prism_model(mdp, f.stream(), type);
  f.commit();
}

}  // namespace tradeoff::exporters
