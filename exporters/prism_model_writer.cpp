#include "exporters/prism_model_writer.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <set>

#include "abstraction/window_gap.h"
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/one_line_text.h"
#include "exporters/state_formulas.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

bool is_absorbing_kind(StateKind k) { return k != StateKind::decision; }

class ModelWriter {
 public:
  ModelWriter(const TriangularMdp& mdp, std::ostream& out, PrismModelType type)
      : mdp_(mdp), out_(out), type_(type), sink_(prism_model_has_sink(mdp)),
        sink_index_(static_cast<StateId>(mdp.state_count())) {}
  // The DTMC of model-sched.prism: `schedules` fixed, selected by sched (or the one of them, with
  // sched defined as 1 when `selectable` is false).
  ModelWriter(const TriangularMdp& mdp, std::ostream& out, const std::vector<FixedSchedule>& schedules,
              bool selectable)
      : ModelWriter(mdp, out, PrismModelType::mdp) {
    schedules_ = &schedules;
    selectable_ = selectable;
  }

  void write() {
    header();
    out_ << (schedules_ ? "dtmc" : type_ == PrismModelType::mdp ? "mdp" : "smg") << "\n\n";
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
    if (schedules_) {
      schedule_header();
      return;
    }
    out_ << "// " << (type_ == PrismModelType::mdp ? "PRISM MDP" : "PRISM-games SMG (one player)")
         << " of the localization schedule: resource-performance trade-off analysis.\n";
    for (const std::string& line : provenance_lines(mdp_)) out_ << "//   " << line << "\n";
    out_ << "//\n";
    if (mdp_.is_triangular() && mdp_.modules() >= 2) {
      const std::string k = std::to_string(mdp_.modules());
      out_ << "// Localization modules (m): ";
      for (int m = 0; m < mdp_.modules(); ++m)
        out_ << (m ? ", " : "") << m << " = " << mdp_.module_names()[static_cast<std::size_t>(m)];
      out_ << ".\n"
              "// States (variable s): s_i^{j,m} is \"at decision point i (waypoint i reached), last localized\n"
              "// at waypoint j, by module m\", 0 <= j <= i <= n; row i holds s_i^0 (not localized since the\n"
              "// start) at s = i + " << k << "*i(i-1)/2, then s_i^{j,m} at that + 1 + (j-1)*" << k << " + m for j >= 1.\n"
              "// Then COLL, TARG and FREE, absorbing in the MDP. The formulas wp, lastloc, lastmod and the\n"
              "// labels \"by_NAME\" (below) decode s. s is the state index of tradeoff's MDP; PRISM numbers\n"
              "// only the reachable states (in order of s), so map its indices through -exportstates.\n";
    } else if (mdp_.is_triangular()) {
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
    if (mdp_.is_triangular() && mdp_.modules() >= 2) {
      out_ << "// Actions: [on_NAME] next law with module NAME on (offered where NAME localized last, and\n"
              "// at the start for every module), [off] next law on odometry only, [sbo_NAME] start, boot\n"
              "// and switch module NAME on over the next laws, [end] finish at the last waypoint (to TARG\n"
              "// or FREE), [stay] absorbing.\n"
              "// Probabilities are k/N: k of the N particles leaving a state arrive in the next one.\n";
    } else if (mdp_.is_triangular()) {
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

  void schedule_header() {
    const std::size_t k = schedules_->size();
    out_ << "// PRISM DTMC of the localization schedule with the schedule fixed: model.prism (the MDP) in\n"
            "// which every state takes its actions with the schedule's probabilities, so that\n"
            "// P=? [ F \"targ\" ], P=? [ F \"coll\" ] and R{\"energy\"}=? [ C ] give the schedule's values.\n";
    for (const std::string& line : provenance_lines(mdp_)) out_ << "//   " << line << "\n";
    out_ << "//\n"
            "// States, labels, formulas and reward structures are those of model.prism (same s). SINK is\n"
            "// not part of the MDP: coll, targ and free each take one [stay] step into it, so that the\n"
            "// one-shot rewards \"targ_r\" and \"coll_r\" count reaching them once.\n";
    if (selectable_)
      out_ << "// The constant sched selects the schedule (-const sched=K, or in the GUI); PRISM refuses others:\n";
    else
      out_ << "// One schedule (sched is defined as 1, so PRISM refuses -const sched=K):\n";
    for (std::size_t s = 0; s < k; ++s) out_ << "//   " << s + 1 << ": " << one_line_text((*schedules_)[s].name) << "\n";
    out_ << "// A choice a schedule takes surely keeps its command of model.prism, guarded by the schedules\n"
            "// that take it (no guard: all of them). A randomized choice is one [mix] step: each outcome's\n"
            "// probability is the schedule's weight of the action times the action's k/N, and its rewards\n"
            "// are the weighted sums, so every expected value is the schedule's.\n\n";
  }

  void constants() {
    for (StateId s = 0; s < mdp_.state_count(); ++s) {
      const MdpState& st = mdp_.state(s);
      if (!is_absorbing_kind(st.kind)) continue;
      out_ << "const int " << state_constant_name(st.kind) << " = " << s << ";  // "
           << state_description(mdp_, s) << "\n";
    }
    if (sink_)
      out_ << "const int SINK = " << sink_index_
           << ";  // after coll, targ or free; not part of the MDP (see above)\n";
    if (!schedules_) {
      // Defined, so that PRISM refuses -const sched=K here ("already defined") instead of ignoring
      // it: schedules are fixed in model-sched.prism (docs/exporters.md).
      out_ << "const int sched = 0;  // no schedule fixed: every action is open (a schedule: model-sched.prism)\n\n";
    } else if (selectable_) {
      out_ << "const int sched;  // the schedule, 1.." << schedules_->size() << " (see above)\n";
      out_ << "const int SCHEDULES = " << schedules_->size() << ";\n\n";
    } else {
      out_ << "const int sched = 1;  // the one schedule of this file\n";
      out_ << "const int SCHEDULES = 1;\n\n";
    }
  }

  void player() {
    // Only labels that occur may be listed; fixed order first, then any others sorted.
    std::set<std::string> used;
    for (const MdpState& st : mdp_.states())
      for (const std::string& l : action_labels(mdp_, st)) used.insert(l);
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
    if (schedules_)
      out_ << "  s : [0..(sched>=1 & sched<=SCHEDULES ? " << top << " : -1)] init " << mdp_.initial()
           << ";  // sched outside 1..SCHEDULES empties this range: PRISM stops with \"Invalid range\"\n";
    else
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
      const std::vector<std::string> labels = action_labels(mdp_, st);
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        const Choice& ch = st.choices[c];
        const std::string guard = command_guard(s, c);
        if (guard == kNever) continue;
        out_ << "  " << padded_action_label(labels[c]) << " s=" << value(s) << guard << " -> ";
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
      mix_commands(s);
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
    write_state_formulas(mdp_, out_);
    out_ << "\n";
  }

  void reward(const char* name, const char* comment, double Choice::*field) {
    out_ << "// " << comment << "\n";
    out_ << "rewards \"" << name << "\"\n";
    for (StateId s = 0; s < mdp_.state_count(); ++s) {
      const MdpState& st = mdp_.state(s);
      const std::vector<std::string> labels = action_labels(mdp_, st);
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        const double v = st.choices[c].*field;
        if (v == 0.0 || (schedules_ && command_guard(s, c) == kNever)) continue;
        out_ << "  " << padded_action_label(labels[c]) << " s=" << value(s) << " : " << format_double(v) << ";\n";
      }
      if (schedules_ && st.kind == StateKind::decision)
        for (std::size_t k = 0; k < schedules_->size(); ++k) {
          if (deterministic_choice(k, s) >= 0) continue;
          std::string sum;
          const std::vector<double>& p = (*schedules_)[k].probability[s];
          for (std::size_t c = 0; c < st.choices.size(); ++c)
            if (p[c] > 0.0 && st.choices[c].*field != 0.0)
              sum += (sum.empty() ? "" : " + ") + format_double(p[c]) + "*" + format_double(st.choices[c].*field);
          if (!sum.empty()) out_ << "  [mix]  s=" << value(s) << schedule_guard({k}) << " : " << sum << ";\n";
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
      const std::vector<std::string> labels = action_labels(mdp_, st);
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

  static constexpr const char* kNever = "\x01never";  // command_guard: no schedule takes the choice

  // The choice schedule k takes surely at s, or -1 when it randomizes there (a state where it
  // gives no choice any weight takes its first, as every state needs a step).
  int deterministic_choice(std::size_t k, StateId s) const {
    const std::vector<double>& p = (*schedules_)[k].probability[s];
    int only = -1, positive = 0;
    for (std::size_t c = 0; c < p.size(); ++c)
      if (p[c] > 0.0) {
        only = static_cast<int>(c);
        ++positive;
      }
    return positive == 0 ? 0 : positive == 1 ? only : -1;
  }

  // " & sched=2", " & (sched=1 | sched=3)", or "" when the schedules are all of them.
  std::string schedule_guard(const std::vector<std::size_t>& ks) const {
    if (ks.size() == schedules_->size()) return "";
    std::string g;
    for (std::size_t k : ks) g += (g.empty() ? "" : " | ") + ("sched=" + std::to_string(k + 1));
    return ks.size() == 1 ? " & " + g : " & (" + g + ")";
  }

  // The guard added to the command of choice c at s: "" in model.prism and for absorbing states.
  std::string command_guard(StateId s, std::size_t c) const {
    if (!schedules_ || mdp_.state(s).kind != StateKind::decision) return "";
    std::vector<std::size_t> ks;
    for (std::size_t k = 0; k < schedules_->size(); ++k)
      if (deterministic_choice(k, s) == static_cast<int>(c)) ks.push_back(k);
    return ks.empty() ? kNever : schedule_guard(ks);
  }

  // One [mix] command per schedule that randomizes at s: outcome by outcome, the weighted k/N.
  void mix_commands(StateId s) {
    const MdpState& st = mdp_.state(s);
    if (!schedules_ || st.kind != StateKind::decision) return;
    const std::vector<std::string> labels = action_labels(mdp_, st);
    for (std::size_t k = 0; k < schedules_->size(); ++k) {
      if (deterministic_choice(k, s) >= 0) continue;
      const std::vector<double>& p = (*schedules_)[k].probability[s];
      std::map<StateId, std::vector<std::string>> terms;  // by target, in the order of s
      std::string picks;
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        if (!(p[c] > 0.0)) continue;
        const std::string w = format_double(p[c]);
        picks += (picks.empty() ? "" : ", ") + labels[c] + " " + w;
        for (const Transition& t : st.choices[c].transitions) {
          if (t.probability <= 0.0) continue;
          const std::string q = format_probability(mdp_, t);
          terms[t.target].push_back(q == "1" ? w : w + "*" + q);
        }
      }
      out_ << "  [mix]  s=" << value(s) << schedule_guard({k}) << " -> ";
      bool first = true;
      for (const auto& [target, ts] : terms) {
        std::string sum;
        for (const std::string& t : ts) sum += (sum.empty() ? "" : " + ") + t;
        out_ << (first ? "" : " + ") << (ts.size() > 1 ? "(" + sum + ")" : sum) << " : (s'=" << value(target) << ")";
        first = false;
      }
      out_ << ";  // " << one_line_text((*schedules_)[k].name) << ": " << picks << "\n";
    }
  }

  const TriangularMdp& mdp_;
  std::ostream& out_;
  PrismModelType type_;
  bool sink_;
  StateId sink_index_;
  const std::vector<FixedSchedule>* schedules_ = nullptr;
  bool selectable_ = true;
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

void write_schedule_model(const TriangularMdp& mdp, const std::vector<FixedSchedule>& schedules, std::ostream& out,
                          bool selectable) {
  if (schedules.empty()) throw std::invalid_argument("write_schedule_model: no schedule given");
  if (!selectable && schedules.size() != 1)
    throw std::invalid_argument("write_schedule_model: a file without -const sched holds one schedule");
  for (const FixedSchedule& f : schedules) {
    if (f.probability.size() != mdp.state_count())
      throw std::invalid_argument("write_schedule_model: schedule " + f.name + " does not fit the MDP");
    for (StateId s = 0; s < mdp.state_count(); ++s)
      if (f.probability[s].size() != mdp.state(s).choices.size())
        throw std::invalid_argument("write_schedule_model: schedule " + f.name + " does not fit the MDP");
  }
  ModelWriter(mdp, out, schedules, selectable).write();
}

}  // namespace tradeoff::exporters
