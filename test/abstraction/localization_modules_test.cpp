// Several localization modules in a scenario (docs/scenario-format.md "localization_modules"):
// the loader's rules and messages, and the abstraction's MDP with states s_i^{j,m}. With common
// random numbers two copies of one module build, state for state, the one-module MDP; a module
// that only costs more is never chosen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "abstraction/mdp_builder.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "scenario_fixtures.h"
#include "solver/off_path.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"

namespace tradeoff {
namespace {

// The fixture scenario with its one module replaced by `modules` (the YAML of the list) and its
// sensors by `sensors` (the YAML of the mapping).
std::string with_modules(const std::string& sensors, const std::string& modules,
                         std::map<std::string, std::string> over = {}) {
  std::string text = testing::scenario_yaml(std::move(over));
  const std::size_t s0 = text.find("sensors:\n"), s1 = text.find("controller:");
  text.replace(s0, s1 - s0, "sensors: " + sensors + "\n");
  const std::size_t m0 = text.find("localization_module:"), m1 = text.find('\n', m0);
  text.replace(m0, m1 - m0, "localization_modules: " + modules);
  return text;
}

const char* kTwoCopies =
    "[{name: a, sensors: [localization], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0},"
    " {name: b, sensors: [localization], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}]";
const char* kSensors = "{odometry: {sigma: 0.2, rate_hz: 16}, localization: {sigma: 0.03, rate_hz: 16}}";

std::string message_of(const std::string& yaml) {
  try {
    load_scenario_text(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

BuildOptions quiet(unsigned threads = 1) {
  BuildOptions o;
  o.threads = threads;
  o.show_progress = false;
  return o;
}

TEST(LocalizationModules, LoaderReadsAListOfNamedModules) {
  const Scenario sc = load_scenario_text(
      with_modules("{odometry: {sigma: 0.2, rate_hz: 16}, gnss: {sigma: 0.5, rate_hz: 8}, lidar: {sigma: 0.02, "
                   "rate_hz: 16}, camera: {sigma: 0.02, rate_hz: 16}}",
                   "[{name: gnss, sensors: [gnss], boot_time_s: 2, boot_energy_j: 4, on_power_w: 1.5},"
                   " {name: fused, sensors: [lidar, camera], boot_time_s: 5, boot_energy_j: 40, on_power_w: 9}]"),
      "s.yaml");
  ASSERT_EQ(sc.module_count(), 2);
  EXPECT_EQ(sc.module(0).name, "gnss");
  EXPECT_DOUBLE_EQ(sc.module(0).sensor.sigma, 0.5);
  EXPECT_DOUBLE_EQ(sc.module(0).sensor.rate_hz, 8.0);
  EXPECT_DOUBLE_EQ(sc.module(0).on_power_w, 1.5);
  // Two sensors of sigma 0.02 at one rate are one measurement of sigma 0.02 / sqrt(2).
  EXPECT_NEAR(sc.module(1).sensor.sigma, 0.02 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(sc.module(1).sensor_names, (std::vector<std::string>{"lidar", "camera"}));
  EXPECT_EQ(sc.mdp_module_names(), (std::vector<std::string>{"gnss", "fused"}));
  // The one-module spelling is a list of one, whose MDP keeps the paper's action names.
  const Scenario one = load_scenario_text(testing::scenario_yaml(), "s.yaml");
  ASSERT_EQ(one.module_count(), 1);
  EXPECT_TRUE(one.mdp_module_names().empty());
  EXPECT_DOUBLE_EQ(one.module(0).sensor.sigma, 0.03);
}

// A position fix fused with wheel odometry: every component measured, each by its own sensor
// (both measure theta: their information adds).
TEST(LocalizationModules, SensorsOfAModuleFusePerComponent) {
  const Scenario sc = load_scenario_text(
      with_modules("{odometry: {sigma: [0.05, 0.02], rate_hz: 16, measures: [v, theta]}, gnss: {sigma: 0.3, rate_hz: 16,"
                   " measures: [x1, x2]}, lidar: {sigma: [0.02, 0.02, 0.01], rate_hz: 16, measures: [x1, x2, theta]}}",
                   "[{name: gnss, sensors: [gnss, odometry], boot_time_s: 2, boot_energy_j: 4, on_power_w: 1.5},"
                   " {name: lidar, sensors: [lidar, odometry], boot_time_s: 5, boot_energy_j: 40, on_power_w: 9}]"),
      "s.yaml");
  const Sensor& g = sc.module(0).sensor;
  EXPECT_EQ(g.measures, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(g.component_sigma, (std::vector<double>{0.3, 0.3, 0.05, 0.02}));
  const Sensor& l = sc.module(1).sensor;
  EXPECT_EQ(l.measures, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(l.component_sigma.size(), 4u);
  EXPECT_DOUBLE_EQ(l.component_sigma[2], 0.05);
  EXPECT_NEAR(l.component_sigma[3], 1.0 / std::sqrt(1.0 / 0.0001 + 1.0 / 0.0004), 1e-15);
}

TEST(LocalizationModules, LoaderRefusesWhatCannotBeMeant) {
  const std::string one = "{name: a, sensors: [localization], boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}";
  struct Case {
    std::string yaml, field, words;
  };
  const std::vector<Case> cases = {
      {with_modules(kSensors, "[" + one + "]") + "localization_module: {boot_time_s: 5, boot_energy_j: 1, on_power_w: 1}\n",
       "localization_module", "together with localization_modules"},
      {with_modules(kSensors, "[" + one + ", " + one + "]"), "localization_modules[1].name", "used twice"},
      {with_modules(kSensors, "[{name: a, sensors: [lidar], boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}]"),
       "localization_modules[0].sensors[0]", "no sensor 'lidar'; expected one of: odometry, localization"},
      {with_modules(kSensors, "[{name: 2d, sensors: [localization], boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}]"),
       "localization_modules[0].name", "expected a module name"},
      {with_modules("{odometry: {sigma: 0.2, rate_hz: 16}, localization: {sigma: 0.03, rate_hz: 16}, spare: {sigma: 1, "
                    "rate_hz: 4}}",
                    "[" + one + "]"),
       "sensors.spare", "used by no module"},
      {with_modules("{odometry: {sigma: 0.2, rate_hz: 16}, localization: {sigma: 0.03, rate_hz: 16}, gnss: {sigma: 1, "
                    "rate_hz: 4}}",
                    "[{name: a, sensors: [localization, gnss], boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}]"),
       "sensors.gnss", "only sensors of the same period fuse into one measurement"},
      {with_modules(kSensors, "[{name: a, sensors: [localization], boot_time_s: 5, on_power_w: 8}]"),
       "localization_modules[0].boot_energy_j", "missing"},
      {with_modules(kSensors, "[{name: a, sensors: [localization], boot_time_s: 5, boot_energy_j: 4, on_power_w: 8, "
                              "rate_hz: 3}]"),
       "localization_modules[0].rate_hz", "unknown key"},
      {with_modules(kSensors, "[]"), "localization_modules", "expected a list of 1 to 8 modules"},
      {testing::scenario_yaml({{"module", "[{boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}]"}}),
       "localization_module", "several modules are a list under localization_modules"},
  };
  for (const Case& c : cases) {
    const std::string m = message_of(c.yaml);
    EXPECT_NE(m.find("field '" + c.field + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(c.words), std::string::npos) << m;
    EXPECT_NE(m.find("s.yaml:"), std::string::npos) << m;  // the file and its line
  }
}

// |S| = (n+1) + K n(n+1)/2 + 3, and the choices: K + 1 at s_0^0, 2 at every s_i^{i,m}, one off
// plus one sbo per module whose boot fits at every s_i^{j,m} with j < i, one end per s_n^*.
TEST(LocalizationModules, BuiltMdpFollowsTheSizeFormula) {
  const std::string modules =
      "[{name: a, sensors: [localization], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0},"
      " {name: b, sensors: [localization], boot_time_s: 1.0, boot_energy_j: 4.0, on_power_w: 8.0},"
      " {name: c, sensors: [localization], boot_time_s: 9.0, boot_energy_j: 40.0, on_power_w: 8.0}]";
  const Scenario sc = load_scenario_text(
      with_modules(kSensors, modules, {{"waypoints", "[[2.0, 1.6], [3.0, 2.4], [4.0, 3.0], [5.0, 3.6], [6.1, 4.5]]"},
                                       {"abstraction", "{particles: 50, seed: 3}"},
                                       {"target", "[[5.75, 4.15], [6.45, 4.15], [6.45, 4.85], [5.75, 4.85]]"}}),
      "s.yaml");
  const TriangularMdp mdp = build_mdp(sc, quiet(2));
  const int n = 5, k = 3;
  ASSERT_EQ(mdp.modules(), k);
  EXPECT_EQ(mdp.state_count(), static_cast<std::size_t>((n + 1) + k * n * (n + 1) / 2 + 3));
  const SimulationSetup setup(sc);
  std::size_t expected = (k + 1) + 3 + (1 + static_cast<std::size_t>(k) * n);  // s_0^0, sinks, ends
  std::size_t sbo_fits_for_some = 0;
  for (int i = 1; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : k); ++m) {
        if (i == j) {
          expected += 2;
          continue;
        }
        expected += 1;
        for (int b = 0; b < k; ++b) expected += setup.offers_sbo(i, j, b) ? 1 : 0;
      }
  for (int i = 1; i < n; ++i)
    for (int b = 0; b < k; ++b) sbo_fits_for_some += setup.offers_sbo(i, 0, b) ? 1 : 0;
  EXPECT_EQ(mdp.choice_count(), expected);
  // The boots differ: the short one fits later than the long one.
  EXPECT_TRUE(setup.offers_sbo(n - 1, 0, 1));
  EXPECT_FALSE(setup.offers_sbo(n - 1, 0, 2));
  EXPECT_GT(sbo_fits_for_some, 0u);
  const auto defect = mdp.structure_defect();
  EXPECT_FALSE(defect.has_value()) << defect->problem;
}

// Common random numbers: every module's diagonal draws the one-module MDP's numbers, so two
// copies of the module make each s_i^{j,a} and s_i^{j,b} the one-module s_i^j exactly.
TEST(LocalizationModules, TwoCopiesOfTheModuleBuildTheOneModuleMdpStateForState) {
  for (const char* belief : {"nominal", "on-chain"}) {
    SCOPED_TRACE(belief);
    const std::string ab = std::string("{particles: 200, seed: 3, belief: ") + belief + "}";
    const Scenario one = load_scenario_text(testing::scenario_yaml({{"abstraction", ab}}), "s.yaml");
    const Scenario two = load_scenario_text(with_modules(kSensors, kTwoCopies, {{"abstraction", ab}}), "s.yaml");
    const TriangularMdp m1 = build_mdp(one, quiet(1));
    const TriangularMdp m2 = build_mdp(two, quiet(2));
    const int n = m1.waypoints();
    auto same = [&](const Choice& a, const Choice& b, int module) {
      EXPECT_EQ(a.action, b.action);
      EXPECT_EQ(a.energy_j, b.energy_j);
      EXPECT_EQ(a.energy_loc_j, b.energy_loc_j);
      EXPECT_EQ(a.duration_s, b.duration_s);
      ASSERT_EQ(a.transitions.size(), b.transitions.size());
      for (std::size_t t = 0; t < a.transitions.size(); ++t) {
        EXPECT_EQ(a.transitions[t].count, b.transitions[t].count);
        const MdpState& ta = m1.state(a.transitions[t].target);
        const MdpState& tb = m2.state(b.transitions[t].target);
        EXPECT_EQ(ta.kind, tb.kind);
        EXPECT_EQ(ta.i, tb.i);
        EXPECT_EQ(ta.j, tb.j);
        if (tb.kind == StateKind::decision && tb.j > 0 && (a.action == Action::on || a.action == Action::sbo)) {
          EXPECT_EQ(tb.m, b.module);
        } else if (tb.kind == StateKind::decision && tb.j > 0) {
          EXPECT_EQ(tb.m, module);
        }
      }
    };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= i; ++j)
        for (int m = 0; m < (j == 0 ? 1 : 2); ++m) {
          const MdpState& s1 = m1.state(m1.decision_state(i, j));
          const MdpState& s2 = m2.state(m2.decision_state(i, j, m));
          EXPECT_EQ(s1.reached, s2.reached);
          // Each one-module choice once per module where every module is offered (on at s_0^0,
          // sbo), else once.
          std::size_t total = 0;
          for (const Choice& c1 : s1.choices) {
            const std::size_t copies = (c1.action == Action::on && i == 0) || c1.action == Action::sbo ? 2 : 1;
            std::size_t found = 0;
            for (const Choice& c2 : s2.choices)
              if (c2.action == c1.action) {
                same(c1, c2, m);
                ++found;
              }
            EXPECT_EQ(found, copies) << m2.state_label(m2.decision_state(i, j, m));
            total += copies;
          }
          EXPECT_EQ(s2.choices.size(), total);
        }
    const std::vector<Objective> objectives = {Objective::p_targ, Objective::p_coll, Objective::e_energy};
    const ParetoFront f1 = compute_pareto_front(m1, objectives), f2 = compute_pareto_front(m2, objectives);
    ASSERT_EQ(f1.vertices.size(), f2.vertices.size());
    for (std::size_t v = 0; v < f1.vertices.size(); ++v)
      for (Objective o : objectives) EXPECT_DOUBLE_EQ(f1.vertices[v].values.get(o), f2.vertices[v].values.get(o));
  }
}

// A module worse in every respect (more power, a worse sigma, the same rate and boot) is in the
// support of no Pareto vertex: no vertex switches it on where it goes.
TEST(LocalizationModules, AModuleWorseInEveryRespectIsInTheSupportOfNoVertex) {
  const Scenario sc = load_scenario_text(
      with_modules("{odometry: {sigma: 0.2, rate_hz: 16}, good: {sigma: 0.03, rate_hz: 16}, worse: {sigma: 0.045,"
                   " rate_hz: 16}}",
                   "[{name: worse, sensors: [worse], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 10.0},"
                   " {name: good, sensors: [good], boot_time_s: 5.0, boot_energy_j: 40.0, on_power_w: 8.0}]",
                   {{"waypoints", "[[2.0, 1.6], [3.0, 2.4], [4.0, 3.0], [5.0, 3.6], [6.1, 4.5]]"},
                    {"target", "[[5.75, 4.15], [6.45, 4.15], [6.45, 4.85], [5.75, 4.85]]"},
                    {"abstraction", "{particles: 2000, seed: 1, belief: on-chain}"}}),
      "s.yaml");
  const TriangularMdp mdp = build_mdp(sc, quiet(2));
  const ParetoFront f = compute_pareto_front(
      mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration});
  ASSERT_GE(f.vertices.size(), 3u);
  std::size_t good = 0;
  for (const ParetoVertex& v : f.vertices) {
    const std::vector<bool> reached = states_reached(mdp, Policy::deterministic(mdp, v.choice));
    for (StateId s = 0; s < mdp.state_count(); ++s) {
      if (!reached[s] || mdp.state(s).kind != StateKind::decision) continue;
      const Choice& c = mdp.state(s).choices[v.choice[s]];
      if (c.action != Action::on && c.action != Action::sbo) continue;
      EXPECT_EQ(c.module, 1) << "a vertex takes " << mdp.action_label(c) << " at " << mdp.state_label(s);
      ++good;
    }
  }
  EXPECT_GT(good, 0u);
}

TEST(LocalizationModules, MdpIsTheSameForAnyThreadCount) {
  const Scenario sc = load_scenario_text(
      with_modules("{odometry: {sigma: 0.2, rate_hz: 16}, gnss: {sigma: 0.3, rate_hz: 8}, lidar: {sigma: 0.02, "
                   "rate_hz: 16}}",
                   "[{name: gnss, sensors: [gnss], boot_time_s: 2, boot_energy_j: 4, on_power_w: 1.5},"
                   " {name: lidar, sensors: [lidar], boot_time_s: 5, boot_energy_j: 40, on_power_w: 9}]"),
      "s.yaml");
  std::ostringstream a, b;
  write_mdp_json(build_mdp(sc, quiet(1)), a);
  write_mdp_json(build_mdp(sc, quiet(2)), b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_NE(a.str().find("\"on:gnss\""), std::string::npos);
  EXPECT_NE(a.str().find("\"sbo:lidar\""), std::string::npos);
}

}  // namespace
}  // namespace tradeoff
