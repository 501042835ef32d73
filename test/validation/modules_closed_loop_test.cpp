// The closed loop with several localization modules: its robots draw the numbers of the
// one-module loop (common random numbers), so with two copies of one module any schedule that
// uses them, in any mix, gives each robot exactly the one-module outcome; and each module's boot
// and on steps are charged to that module's power.
#include <gtest/gtest.h>

#include <string>

#include "../abstraction/scenario_fixtures.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "solver/schedule.h"
#include "validation/closed_loop_robot.h"

namespace tradeoff {
namespace {

// The fixture with its module listed as `modules` (a YAML list over the sensor `localization`).
Scenario with_modules(const std::string& modules) {
  std::string text = testing::scenario_yaml({{"abstraction", "{particles: 50, seed: 3}"}});
  const std::size_t m0 = text.find("localization_module:"), m1 = text.find('\n', m0);
  text.replace(m0, m1 - m0, "localization_modules: " + modules);
  return load_scenario_text(text, "s.yaml");
}

// A randomized one-module schedule over every action the triangle can offer (unoffered ones get 0).
Schedule one_module_schedule(const SimulationSetup& setup, int n) {
  Schedule s(n);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j) {
      if (i == n) {
        s.set_probability(i, j, Action::end, 1.0);
      } else if (i == j) {
        s.set_probability(i, j, Action::on, 0.6);
        s.set_probability(i, j, Action::off, 0.4);
      } else if (setup.offers_sbo(i, j)) {
        s.set_probability(i, j, Action::off, 0.5);
        s.set_probability(i, j, Action::sbo, 0.5);
      } else {
        s.set_probability(i, j, Action::off, 1.0);
      }
    }
  return s;
}

TEST(ModulesClosedLoop, TwoCopiesInAnyMixGiveEveryRobotTheOneModuleOutcome) {
  const std::string copy = "sensors: [localization], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}";
  const Scenario one = load_scenario_text(testing::scenario_yaml({{"abstraction", "{particles: 50, seed: 3}"}}), "s.yaml");
  const Scenario two = with_modules("[{name: a, " + copy + ", {name: b, " + copy + "]");
  const SimulationSetup s1(one), s2(two);
  const int n = one.waypoint_count();
  const Schedule base = one_module_schedule(s1, n);
  // The same distributions over the two copies: on with the module that is on (at s_0^0 and in
  // the sbo, a module chosen by the state), so that the robots switch between the copies.
  Schedule mixed(n, {"a", "b"});
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : 2); ++m) {
        const int pick = (i + j + m) % 2;
        for (Action a : Schedule::kActions) {
          const double p = base.probability(i, j, a);
          const int module = a == Action::on ? (i == 0 ? pick : m) : a == Action::sbo ? pick : 0;
          mixed.set_probability(i, j, m, a, module, p);
        }
      }
  const std::vector<RobotOutcome> r1 = simulate_robots(one, s1, base, 11, 0, 300);
  const std::vector<RobotOutcome> r2 = simulate_robots(two, s2, mixed, 11, 0, 300);
  std::size_t used_b = 0, collided = 0, booted = 0;
  for (std::size_t r = 0; r < r1.size(); ++r) {
    EXPECT_EQ(r1[r].collided, r2[r].collided) << r;
    EXPECT_EQ(r1[r].reached_target, r2[r].reached_target) << r;
    EXPECT_EQ(r1[r].steps_total, r2[r].steps_total) << r;
    EXPECT_EQ(r1[r].steps_boot, r2[r].steps_boot) << r;
    EXPECT_EQ(r1[r].steps_on, r2[r].steps_on) << r;
    EXPECT_EQ(r1[r].final_i, r2[r].final_i) << r;
    EXPECT_DOUBLE_EQ(r1[r].energy_loc_j(one), r2[r].energy_loc_j(two)) << r;
    ASSERT_EQ(r2[r].module_steps_on.size(), 2u);
    EXPECT_EQ(r2[r].module_steps_on[0] + r2[r].module_steps_on[1], r2[r].steps_on);
    EXPECT_EQ(r2[r].module_steps_boot[0] + r2[r].module_steps_boot[1], r2[r].steps_boot);
    used_b += r2[r].module_steps_on[1] > 0;
    collided += r1[r].collided;
    booted += r1[r].steps_boot > 0;
  }
  EXPECT_GT(used_b, 0u);  // the mix did use both copies
  EXPECT_GT(booted, 0u);
  (void)collided;
}

TEST(ModulesClosedLoop, EachModuleIsChargedItsOwnPower) {
  const Scenario sc = with_modules(
      "[{name: cheap, sensors: [localization], boot_time_s: 2.0, boot_energy_j: 2.0, on_power_w: 1.0},"
      " {name: dear, sensors: [localization], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}]");
  const SimulationSetup setup(sc);
  const int n = sc.waypoint_count();
  // on:dear from the start, off after waypoint 1, then sbo:cheap where it fits.
  Schedule s(n, {"cheap", "dear"});
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : 2); ++m) {
        if (i == n) s.set_probability(i, j, m, Action::end, 0, 1.0);
        else if (i == 0) s.set_probability(i, j, m, Action::on, 1, 1.0);
        else if (i == j && m == 0) s.set_probability(i, j, m, Action::on, 0, 1.0);
        else if (i == j) s.set_probability(i, j, m, Action::off, 0, 1.0);
        else if (setup.offers_sbo(i, j, 0)) s.set_probability(i, j, m, Action::sbo, 0, 1.0);
        else s.set_probability(i, j, m, Action::off, 0, 1.0);
      }
  const std::vector<RobotOutcome> out = simulate_robots(sc, setup, s, 5, 0, 50);
  std::size_t both = 0;
  for (const RobotOutcome& o : out) {
    const double expected = sc.dt_s * (1.0 * static_cast<double>(o.module_steps_boot[0]) +
                                       1.0 * static_cast<double>(o.module_steps_on[0]) +
                                       8.0 * static_cast<double>(o.module_steps_boot[1]) +
                                       8.0 * static_cast<double>(o.module_steps_on[1]));
    EXPECT_DOUBLE_EQ(o.energy_loc_j(sc), expected);
    EXPECT_EQ(o.module_steps_boot[1], 0u);  // dear is on from the start: never booted
    both += o.module_steps_on[0] > 0 && o.module_steps_on[1] > 0;
  }
  EXPECT_GT(both, 0u);
  // A schedule of other modules is refused, naming both lists.
  Schedule other(n, {"cheap", "gnss"});
  try {
    simulate_robots(sc, setup, other, 5, 0, 1);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(cheap, gnss) are not the scenario's (cheap, dear)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tradeoff
