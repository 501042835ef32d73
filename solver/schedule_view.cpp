#include "solver/schedule_view.h"

#include <fmt/format.h>

namespace tradeoff {
namespace {

// Where `sbo` at s_i^j lands: the decision state it reaches (not coll).
int sbo_target(const TriangularMdp& mdp, StateId s) {
  for (const Choice& c : mdp.state(s).choices)
    if (c.action == Action::sbo)
      for (const Transition& t : c.transitions)
        if (mdp.state(t.target).kind == StateKind::decision) return mdp.state(t.target).i;
  return -1;
}

std::string distribution_text(const Schedule& s, int i, int j) {
  std::string out;
  const auto& d = s.distribution(i, j);
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d[k] > 0.0) out += fmt::format("{}{} {:.4f}", out.empty() ? "" : ", ", action_name(Schedule::kActions[k]), d[k]);
  return out;
}

}  // namespace

std::string schedule_trajectory_view(const TriangularMdp& mdp, const Schedule& schedule) {
  std::string out = fmt::format("{:>4} {:>4}  {:<28} {}\n", "i", "j", "action", "what happens");
  const int n = mdp.waypoints();
  int i = 0, j = 0;
  std::string offs, boots;
  int randomized_on_path = 0;
  while (true) {
    if (!mdp.state(mdp.decision_state(i, j)).built) {
      out += fmt::format("{:>4} {:>4}  {:<28} {}\n", i, j, "-",
                         "beyond the bounded window (not built): the MDP counts these robots as collided");
      break;
    }
    const Action a = schedule.likeliest(i, j);
    std::string action = action_name(a);
    const bool drawn = !schedule.is_deterministic(i, j);
    if (drawn) {
      ++randomized_on_path;
      action = distribution_text(schedule, i, j);
    }
    std::string what;
    int ni = i + 1, nj = j;
    switch (a) {
      case Action::on:
        what = fmt::format("localization on during law {} (to waypoint {})", i + 1, i + 1);
        nj = i + 1;
        break;
      case Action::off:
        if (i == j) {
          what = fmt::format("localization switched off after waypoint {}", i);
          offs += fmt::format(" {}", i);
        } else {
          what = fmt::format("odometry only (last localized at waypoint {})", j);
        }
        break;
      case Action::sbo: {
        const int m = sbo_target(mdp, mdp.decision_state(i, j));
        what = m >= 0 ? fmt::format("localization started after waypoint {}: boots, on again at waypoint {}", i, m)
                      : fmt::format("localization started after waypoint {}: boots (no particle survives it)", i);
        boots += fmt::format(" {}", i);
        ni = nj = m;
        break;
      }
      case Action::end:
      case Action::stay:
        what = fmt::format("end of the trajectory (last localized at waypoint {})", j);
        break;
    }
    if (drawn) what = fmt::format("drawn at random; shown: {}, the likelier: {}", action_name(a), what);
    out += fmt::format("{:>4} {:>4}  {:<28} {}\n", i, j, action, what);
    if (a == Action::end || a == Action::stay || i >= n || ni > n || ni < 0) break;
    i = ni;
    j = nj;
  }
  int randomized = 0;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= a; ++b)
      if (!schedule.is_deterministic(a, b)) ++randomized;
  out += fmt::format("switched off after waypoints:{}\n", offs.empty() ? " none" : offs);
  out += fmt::format("started (booted) after waypoints:{}\n", boots.empty() ? " none" : boots);
  out += fmt::format("randomized states: {} on this path, {} in all\n", randomized_on_path, randomized);
  if (randomized > 0)
    out += "  at a randomized state the robot draws one action at random, with the probabilities shown,\n"
           "  when it reaches that decision point (`tradeoff simulate` draws the same way); the schedule's\n"
           "  values are averages over these draws. This view follows the likelier action there.\n";
  return out;
}

}  // namespace tradeoff
