#include "exporters/robust_model_writer.h"

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "abstraction/window_gap.h"
#include "common/atomic_file.h"
#include "exporters/state_formulas.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

std::string value(const TriangularMdp& mdp, StateId s) {
  const std::string c = state_constant_name(mdp.state(s).kind);
  return c.empty() ? std::to_string(s) : c;
}

// PRISM refuses an interval that starts at 0 (the model's graph must not depend on nature's
// choice); such a lower bound is written as this, which moves any value by less than it per step.
constexpr double kPrismLowestBound = 1e-12;

// "[lo,hi] : (s'=5)" or, for an exact probability, "p : (s'=5)"; `tail` appends more updates.
std::string interval_update(const TriangularMdp& mdp, const IntervalTransition& t, const std::string& tail) {
  const std::string update = "(s'=" + value(mdp, t.target) + ")" + tail;
  if (t.low == t.high) return format_double(t.low) + " : " + update;
  return "[" + format_double(std::max(t.low, kPrismLowestBound)) + "," + format_double(t.high) + "] : " + update;
}

std::size_t most_choices(const TriangularMdp& mdp) {
  std::size_t k = 1;
  for (const MdpState& st : mdp.states()) k = std::max(k, st.choices.size());
  return k;
}

}  // namespace

void write_robust_model(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules, std::ostream& out) {
  const TriangularMdp& mdp = imdp.mdp();
  out << "// PRISM interval MDP of the localization schedule: every probability and reward of model.prism\n"
         "// replaced by bounds that hold for the abstraction's limit (infinitely many particles) with\n"
         "// confidence "
      << format_double(1 - imdp.beta()) << ", all " << imdp.statements()
      << " of them together (Clopper-Pearson intervals, empirical-\n"
         "// Bernstein upper bounds on the reward means, a union bound at beta = "
      << format_double(imdp.beta()) << "; docs/uncertainty.md).\n";
  for (const std::string& line : provenance_lines(mdp)) out << "//   " << line << "\n";
  out << "//\n"
         "// States (variable s) as in model.prism: s = i(i+1)/2 + j is s_i^j, then COLL, TARG, FREE.\n"
         "// An outcome no particle took is still possible: its interval starts at 0, written 1e-12 because\n"
         "// PRISM needs positive lower bounds (this moves a value by less than 1e-12 per step). States no particle\n"
         "// reached have [0,1] on every outcome and the largest reward bound of the model.\n"
         "// Rewards are the upper bounds of the reward means.\n"
         "//\n"
         "// The constant sched selects what is model-checked (give it with -const sched=K, or in the GUI;\n"
         "// PRISM refuses any value not listed here):\n"
         "//   0: every action free, the interval MDP itself (robust optima over all schedules);\n";
  for (std::size_t k = 0; k < schedules.size(); ++k)
    out << "//   " << k + 1 << ": the schedule " << schedules[k].name
        << " alone: at each state an exact pick step (variable a) chooses the action\n"
           "//      with the schedule's probabilities, then the action's interval step follows.\n";
  out << "\nmdp\n\nconst int sched;  // "
      << (schedules.empty() ? std::string("0 only: this file fixes no schedule (`tradeoff run` writes one that does)")
                            : "0.." + std::to_string(schedules.size()) + " (see above)")
      << "\nconst int SCHEDULES = " << schedules.size() << ";\n\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const std::string c = state_constant_name(mdp.state(s).kind);
    if (!c.empty()) out << "const int " << c << " = " << s << ";  // " << state_name(mdp, s) << "\n";
  }
  out << "\nmodule mission\n";
  out << "  s : [0..(sched>=0 & sched<=SCHEDULES ? " << mdp.state_count() - 1 << " : -1)] init " << mdp.initial()
      << ";  // sched outside 0..SCHEDULES empties this range: PRISM stops with \"Invalid range\"\n";
  out << "  a : [0.." << most_choices(mdp) << "] init 0;  // 0: deciding; k: choice k picked (sched > 0)\n";
  if (is_bounded(mdp))
    out << "  // The states beyond the window are not listed: no transition reaches them.\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    if (!st.built) continue;
    out << "\n  // s=" << s << "  " << state_name(mdp, s);
    const std::string d = state_description(mdp, s);
    if (!d.empty()) out << ": " << d;
    out << "\n";
    const std::vector<std::string> labels = action_labels(mdp, st);
    if (st.kind != StateKind::decision) {
      out << "  " << padded_action_label(labels[0]) << " s=" << value(mdp, s) << " -> 1 : (s'=" << value(mdp, s) << ");\n";
      continue;
    }
    for (std::size_t c = 0; c < st.choices.size(); ++c) {
      const IntervalChoice& ic = imdp.choice(s, c);
      for (int fixed = 0; fixed < (schedules.empty() ? 1 : 2); ++fixed) {
        const std::string guard = fixed ? " & a=" + std::to_string(c + 1) + " & sched>0" : " & sched=0";
        const std::string tail = fixed ? "&(a'=0)" : "";
        out << "  " << padded_action_label(labels[c]) << " s=" << value(mdp, s) << guard << " -> ";
        for (std::size_t t = 0; t < ic.transitions.size(); ++t)
          out << (t ? " + " : "") << interval_update(mdp, ic.transitions[t], tail);
        out << ";\n";
      }
    }
    for (std::size_t k = 0; k < schedules.size(); ++k) {
      const std::vector<double>& p = schedules[k].probability[s];
      out << "  []     s=" << value(mdp, s) << " & a=0 & sched=" << k + 1 << " -> ";
      bool first = true;
      for (std::size_t c = 0; c < p.size(); ++c) {
        if (p[c] <= 0.0) continue;
        out << (first ? "" : " + ") << format_double(p[c]) << " : (a'=" << c + 1 << ")";
        first = false;
      }
      if (first) out << "1 : (a'=1)";  // a schedule gives every state a distribution; never empty
      out << ";  // " << schedules[k].name << "\n";
    }
  }
  out << "endmodule\n\n";
  out << "label \"coll\" = s=COLL;\nlabel \"targ\" = s=TARG;\n\n";
  write_state_formulas(mdp, out);
  out << "\n";
  const char* names[3] = {"energy", "energy_loc", "duration"};
  const char* what[3] = {"energy [J]", "energy of the localization module [J]", "duration [s]"};
  for (std::size_t r = 0; r < 3; ++r) {
    out << "// Upper bound on the expected " << what[r] << " per state-action pair.\n";
    out << "rewards \"" << names[r] << "\"\n";
    for (StateId s = 0; s < mdp.state_count(); ++s) {
      const MdpState& st = mdp.state(s);
      if (st.kind != StateKind::decision) continue;
      const std::vector<std::string> labels = action_labels(mdp, st);
      for (std::size_t c = 0; c < st.choices.size(); ++c) {
        const double v = imdp.choice(s, c).reward_high[r];
        if (v != 0.0)
          out << "  " << padded_action_label(labels[c]) << " s=" << value(mdp, s) << " : " << format_double(v) << ";\n";
      }
    }
    out << "endrewards\n\n";
  }
}

void write_robust_props(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules, std::ostream& out) {
  out << "// Robust properties of model-robust.prism (confidence " << format_double(1 - imdp.beta())
      << "). Run with -const sched=K:\n"
         "//   sched=0: the robust optima over all schedules (max over schedules of the worst case over\n"
         "//            the intervals for P_targ, min of the worst case for the others);\n";
  for (std::size_t k = 0; k < schedules.size(); ++k)
    out << "//   sched=" << k + 1 << ": the guarantee of " << schedules[k].name
        << " (its actions only, so the max/min over schedules is trivial).\n";
  out << "\n// P_targ is at least\nPmaxmin=? [ F \"targ\" ]\n\n"
         "// P_coll is at most\nPminmax=? [ F \"coll\" ]\n\n"
         "// E_energy [J] is at most\nR{\"energy\"}minmax=? [ F \"done\" ]\n\n"
         "// E_energy_loc [J] is at most\nR{\"energy_loc\"}minmax=? [ F \"done\" ]\n\n"
         "// E_duration [s] is at most\nR{\"duration\"}minmax=? [ F \"done\" ]\n";
}

std::vector<std::string> write_robust_files(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules,
                                            const std::string& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  const std::string model = (fs::path(out_dir) / "model-robust.prism").string();
  const std::string props = (fs::path(out_dir) / "model-robust.props").string();
  {
    AtomicFile f(model);
    write_robust_model(imdp, schedules, f.stream());
    f.commit();
  }
  {
    AtomicFile f(props);
    write_robust_props(imdp, schedules, f.stream());
    f.commit();
  }
  return {model, props};
}

}  // namespace tradeoff::exporters
