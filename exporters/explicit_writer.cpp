#include "exporters/explicit_writer.h"

#include <ostream>

#include "common/atomic_file.h"
#include "exporters/text_format.h"

namespace tradeoff::exporters {
namespace {

// Zero-probability entries are dropped, as PRISM does; this count is the header's third field.
std::size_t transition_count(const TriangularMdp& mdp) {
  std::size_t n = 0;
  for (const MdpState& st : mdp.states())
    for (const Choice& c : st.choices)
      for (const Transition& t : c.transitions) n += t.probability > 0.0 ? 1 : 0;
  return n;
}

// Triangular MDPs: the double nearest to k/N, written so that it reads back bit-identically.
std::string probability_text(const Transition& t) { return format_double(t.probability); }

}  // namespace

const char* reward_name(RewardKind r) {
  switch (r) {
    case RewardKind::energy: return "energy";
    case RewardKind::energy_loc: return "energy_loc";
    case RewardKind::duration: return "duration";
  }
  return "?";
}

double reward_value(const Choice& c, RewardKind r) {
  switch (r) {
    case RewardKind::energy: return c.energy_j;
    case RewardKind::energy_loc: return c.energy_loc_j;
    case RewardKind::duration: return c.duration_s;
  }
  return 0.0;
}

void write_explicit_tra(const TriangularMdp& mdp, std::ostream& out) {
  out << "# Transitions (MDP)\n";
  out << mdp.state_count() << " " << mdp.choice_count() << " " << transition_count(mdp) << "\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    const std::vector<std::string> labels = action_labels(mdp, st);
    for (std::size_t c = 0; c < st.choices.size(); ++c)
      for (const Transition& t : st.choices[c].transitions) {
        if (t.probability <= 0.0) continue;
        out << s << " " << c << " " << t.target << " " << probability_text(t) << " " << labels[c]
            << "\n";
      }
  }
}

void write_explicit_sta(const TriangularMdp& mdp, std::ostream& out) {
  // The variable of model.prism, so that PRISM's -importmodel names states as the model does.
  out << "# States\n(s)\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) out << s << ":(" << s << ")\n";
}

void write_explicit_lab(const TriangularMdp& mdp, std::ostream& out) {
  // PRISM always declares "deadlock"; the MDP has none, so no state carries it.
  out << "# Labels\n0=\"init\" 1=\"deadlock\" 2=\"coll\" 3=\"targ\" 4=\"free\"\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    std::string line;
    if (s == mdp.initial()) line += " 0";
    if (s == mdp.coll()) line += " 2";
    if (s == mdp.targ()) line += " 3";
    if (s == mdp.free()) line += " 4";
    if (!line.empty()) out << s << ":" << line << "\n";
  }
}

void write_explicit_trew(const TriangularMdp& mdp, RewardKind reward, std::ostream& out) {
  // An action reward is repeated on every transition of the choice, as PRISM writes it.
  std::size_t n = 0;
  for (const MdpState& st : mdp.states())
    for (const Choice& c : st.choices)
      if (reward_value(c, reward) != 0.0)
        for (const Transition& t : c.transitions) n += t.probability > 0.0 ? 1 : 0;
  out << "# Reward structure \"" << reward_name(reward) << "\"\n# Transition rewards\n";
  out << mdp.state_count() << " " << mdp.choice_count() << " " << n << "\n";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    for (std::size_t c = 0; c < st.choices.size(); ++c) {
      const double v = reward_value(st.choices[c], reward);
      if (v == 0.0) continue;
      for (const Transition& t : st.choices[c].transitions)
        if (t.probability > 0.0)
          out << s << " " << c << " " << t.target << " " << format_double(v) << "\n";
    }
  }
}

std::vector<std::string> write_explicit_files(const TriangularMdp& mdp, const std::string& prefix) {
  std::vector<std::string> paths;
  auto write = [&](const std::string& path, auto&& fn) {
    AtomicFile f(path);
    fn(f.stream());
    f.commit();
    paths.push_back(path);
  };
  write(prefix + ".tra", [&](std::ostream& o) { write_explicit_tra(mdp, o); });
  write(prefix + ".sta", [&](std::ostream& o) { write_explicit_sta(mdp, o); });
  write(prefix + ".lab", [&](std::ostream& o) { write_explicit_lab(mdp, o); });
  for (RewardKind r : kAllRewards)
    write(prefix + "-" + reward_name(r) + ".trew",
          [&](std::ostream& o) { write_explicit_trew(mdp, r, o); });
  return paths;
}

}  // namespace tradeoff::exporters
