// The path view of a schedule with two localization modules, on schedules whose path is worked
// out by hand from the MDP's transitions: which module is switched on where, switched off, and
// booted, and each module's summary line.
#include "solver/schedule_view.h"

#include <gtest/gtest.h>

#include "solver/random_mdp.h"
#include "solver/reference_schedules.h"

namespace tradeoff {
namespace {

int choice_of(const TriangularMdp& mdp, StateId s, Action a, int module) {
  const auto& cs = mdp.state(s).choices;
  for (std::size_t k = 0; k < cs.size(); ++k)
    if (cs[k].action == a && cs[k].module == module) return static_cast<int>(k);
  return -1;
}

TEST(ScheduleView, SigmaOnOfAModuleSwitchesItOnBeforeTheFirstWaypoint) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(5, 1));
  const Schedule s = schedule_from_policy(mdp, Policy::deterministic(mdp, sigma_on_choices(mdp, 1)));
  const std::string view = schedule_trajectory_view(mdp, s);
  EXPECT_NE(view.find("switch lidar on before waypoint 1: on during law 1"), std::string::npos) << view;
  EXPECT_NE(view.find("lidar on during law 3 (to waypoint 3)"), std::string::npos) << view;
  EXPECT_NE(view.find("lidar: on during laws: 1 2 3 4 5; started (booted) after waypoints: none"), std::string::npos)
      << view;
  EXPECT_NE(view.find("gnss: on during laws: none"), std::string::npos) << view;
  EXPECT_NE(view.find("end of the trajectory (last localized at waypoint 5, by lidar)"), std::string::npos) << view;
}

// gnss for law 1, off after waypoint 1, then at s_2^{1,gnss} the lidar is booted; it
// localizes at the waypoint its sbo reaches and stays on to the end.
TEST(ScheduleView, AHandOverFromOneModuleToTheOtherIsNamed) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(8, 2));
  std::vector<std::uint8_t> choice = sigma_on_choices(mdp, 1);
  auto set = [&](int i, int j, int m, Action a, int module) {
    const StateId s = mdp.decision_state(i, j, m);
    const int k = choice_of(mdp, s, a, module);
    ASSERT_GE(k, 0) << mdp.state_label(s) << " offers no " << action_name(a);
    choice[s] = static_cast<std::uint8_t>(k);
  };
  set(0, 0, 0, Action::on, 0);
  set(1, 1, 0, Action::off, 0);
  set(2, 1, 0, Action::sbo, 1);
  // Where that boot ends, from the MDP's transitions.
  int boot_end = -1;
  for (const Transition& t : mdp.state(mdp.decision_state(2, 1, 0)).choices[choice[mdp.decision_state(2, 1, 0)]].transitions)
    if (mdp.state(t.target).kind == StateKind::decision) boot_end = mdp.state(t.target).i;
  ASSERT_GT(boot_end, 2);
  ASSERT_LT(boot_end, 8);
  const std::string view = schedule_trajectory_view(mdp, schedule_from_policy(mdp, Policy::deterministic(mdp, choice)));
  EXPECT_NE(view.find("switch gnss on before waypoint 1"), std::string::npos) << view;
  EXPECT_NE(view.find("gnss switched off after waypoint 1"), std::string::npos) << view;
  EXPECT_NE(view.find("lidar started after waypoint 2: boots, on again at waypoint " + std::to_string(boot_end)),
            std::string::npos)
      << view;
  std::string laws;
  for (int i = boot_end + 1; i <= 8; ++i) laws += " " + std::to_string(i);
  EXPECT_NE(view.find("lidar: on during laws:" + laws + "; started (booted) after waypoints: 2; switched off after "
                      "waypoints: none"),
            std::string::npos)
      << view;
  EXPECT_NE(view.find("gnss: on during laws: 1; started (booted) after waypoints: none; switched off after waypoints: 1"),
            std::string::npos)
      << view;
  // The rows name the state's module: s_2^{1,gnss}.
  EXPECT_NE(view.find("   2    1 gnss      sbo:lidar"), std::string::npos) << view;
}

}  // namespace
}  // namespace tradeoff
