#include "solver/schedule_view.h"

#include <fmt/format.h>

#include <vector>

namespace tradeoff {
namespace {

// Where sbo (with `module`) at s_i^{j,m} lands: the waypoint of the decision state it reaches (not coll).
int sbo_target(const TriangularMdp& mdp, StateId s, int module) {
  for (const Choice& c : mdp.state(s).choices)
    if (c.action == Action::sbo && c.module == module)
      for (const Transition& t : c.transitions)
        if (mdp.state(t.target).kind == StateKind::decision) return mdp.state(t.target).i;
  return -1;
}

std::string distribution_text(const Schedule& s, int i, int j, int m) {
  std::string out;
  const auto d = s.row(i, j, m);
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d[k] > 0.0)
      out += fmt::format("{}{} {:.4f}", out.empty() ? "" : ", ", s.column_label(static_cast<int>(k)), d[k]);
  return out;
}

// What one module does along the path, for the summary of a schedule with several modules.
struct ModulePath {
  std::string on_laws, starts, offs;
};

}  // namespace

std::string schedule_trajectory_view(const TriangularMdp& mdp, const Schedule& schedule) {
  const bool modular = mdp.modules() >= 2;
  const std::vector<std::string>& names = mdp.module_names();
  auto module_name = [&](int m) { return names.at(static_cast<std::size_t>(m)); };
  // "localization" with one module; the module's name with several.
  auto what_is = [&](int m) { return modular ? module_name(m) : std::string("localization"); };
  std::string out = modular ? fmt::format("{:>4} {:>4} {:<8}  {:<28} {}\n", "i", "j", "m", "action", "what happens")
                            : fmt::format("{:>4} {:>4}  {:<28} {}\n", "i", "j", "action", "what happens");
  auto line = [&](int i, int j, int m, const std::string& action, const std::string& what) {
    if (modular)
      out += fmt::format("{:>4} {:>4} {:<8}  {:<28} {}\n", i, j, j == 0 ? std::string("-") : module_name(m), action,
                         what);
    else
      out += fmt::format("{:>4} {:>4}  {:<28} {}\n", i, j, action, what);
  };
  const int n = mdp.waypoints();
  int i = 0, j = 0, m = 0;
  std::string offs, boots;
  std::vector<ModulePath> paths(static_cast<std::size_t>(mdp.modules()));
  int randomized_on_path = 0;
  while (true) {
    if (!mdp.state(mdp.decision_state(i, j, m)).built) {
      line(i, j, m, "-", "beyond the bounded window (not built): the MDP counts these robots as collided");
      break;
    }
    const ScheduleChoice c = schedule.likeliest(i, j, m);
    const Action a = c.action;
    std::string action = schedule.choice_label(c);
    const bool drawn = !schedule.is_deterministic(i, j, m);
    if (drawn) {
      ++randomized_on_path;
      action = distribution_text(schedule, i, j, m);
    }
    std::string what;
    int ni = i + 1, nj = j, nm = m;
    switch (a) {
      case Action::on:
        what = fmt::format("{} on during law {} (to waypoint {})", what_is(c.module), i + 1, i + 1);
        if (modular && (i == 0 || c.module != m || i != j))
          what = fmt::format("switch {} on before waypoint {}: on during law {}", module_name(c.module), i + 1, i + 1);
        nj = i + 1;
        nm = c.module;
        if (modular) paths[static_cast<std::size_t>(c.module)].on_laws += fmt::format(" {}", i + 1);
        break;
      case Action::off:
        if (i == j && i > 0) {
          what = fmt::format("{} switched off after waypoint {}", what_is(m), i);
          offs += fmt::format(" {}", i);
          if (modular) paths[static_cast<std::size_t>(m)].offs += fmt::format(" {}", i);
        } else if (i == j) {
          what = fmt::format("localization switched off after waypoint {}", i);
          offs += fmt::format(" {}", i);
        } else {
          what = modular && j >= 1 ? fmt::format("odometry only (last localized at waypoint {}, by {})", j, module_name(m))
                                   : fmt::format("odometry only (last localized at waypoint {})", j);
        }
        break;
      case Action::sbo: {
        const int k = sbo_target(mdp, mdp.decision_state(i, j, m), c.module);
        const std::string who = what_is(c.module);
        what = k >= 0 ? fmt::format("{} started after waypoint {}: boots, on again at waypoint {}", who, i, k)
                      : fmt::format("{} started after waypoint {}: boots (no particle survives it)", who, i);
        boots += fmt::format(" {}", i);
        if (modular) paths[static_cast<std::size_t>(c.module)].starts += fmt::format(" {}", i);
        ni = nj = k;
        nm = c.module;
        break;
      }
      case Action::end:
      case Action::stay:
        what = modular && j >= 1
                   ? fmt::format("end of the trajectory (last localized at waypoint {}, by {})", j, module_name(m))
                   : fmt::format("end of the trajectory (last localized at waypoint {})", j);
        break;
    }
    if (drawn) what = fmt::format("drawn at random; shown: {}, the likelier: {}", schedule.choice_label(c), what);
    line(i, j, m, action, what);
    if (a == Action::end || a == Action::stay || i >= n || ni > n || ni < 0) break;
    i = ni;
    j = nj;
    m = nm;
  }
  int randomized = 0;
  schedule.for_each_row([&](int a, int b, int k) {
    if (!schedule.is_deterministic(a, b, k)) ++randomized;
  });
  out += fmt::format("switched off after waypoints:{}\n", offs.empty() ? " none" : offs);
  out += fmt::format("started (booted) after waypoints:{}\n", boots.empty() ? " none" : boots);
  if (modular)
    for (int k = 0; k < mdp.modules(); ++k) {
      const ModulePath& p = paths[static_cast<std::size_t>(k)];
      out += fmt::format("{}: on during laws:{}; started (booted) after waypoints:{}; switched off after waypoints:{}\n",
                         module_name(k), p.on_laws.empty() ? " none" : p.on_laws,
                         p.starts.empty() ? " none" : p.starts, p.offs.empty() ? " none" : p.offs);
    }
  out += fmt::format("randomized states: {} on this path, {} in all\n", randomized_on_path, randomized);
  if (randomized > 0)
    out += "  at a randomized state the robot draws one action at random, with the probabilities shown,\n"
           "  when it reaches that decision point (`tradeoff simulate` draws the same way); the schedule's\n"
           "  values are averages over these draws. This view follows the likelier action there.\n";
  return out;
}

}  // namespace tradeoff
