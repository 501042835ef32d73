// The sweep file and the planned designs: every axis form expands to the designs a reader of the
// file expects (checked on the resolved scenarios as the scenario loader reads them back), the
// shipped example plans to the paper's 2 x 3 x 3 hardware question, and every kind of bad sweep
// file is refused before anything runs with the file, the line of the culprit and the designs.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <set>

#include "abstraction/scenario_loader.h"
#include "common/input_error.h"
#include "sweep/design_plan.h"
#include "sweep/sweep_spec.h"

namespace tradeoff::sweep {
namespace {

const std::string kSource = TRADEOFF_SOURCE_DIR;
const std::string kTiny = kSource + "/scenarios/tiny.yaml";

SweepSpec spec_of(const std::string& body) {
  return load_sweep_spec_text("base: " + kTiny + "\n" + body, "s.yaml", ".");
}

// The InputError a sweep text raises (in the spec or in planning), or fails the test.
InputError error_of(const std::string& text) {
  try {
    plan_sweep(load_sweep_spec_text(text, "s.yaml", "."));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, "", "");
}

Scenario scenario_of(const Design& d) { return load_scenario_text(d.scenario_yaml, d.id); }

TEST(SweepSpec, FactorialOfListRangeAndVariantsInFileOrderLastAxisFastest) {
  const SweepPlan plan = plan_sweep(spec_of(
      "axes:\n"
      "  power_set:\n"
      "    low: {power.base_w: 30, localization_module.on_power_w: 2}\n"
      "    high: {power.base_w: 50, localization_module.on_power_w: 9}\n"
      "  localization_module.boot_time_s: {from: 2, to: 10, step: 4}\n"
      "  abstraction.particles: [100, 200]\n"));
  ASSERT_EQ(plan.designs.size(), 12u);
  EXPECT_EQ(plan.parameter_names, (std::vector<std::string>{"power_set", "localization_module.boot_time_s", "abstraction.particles"}));
  EXPECT_EQ(plan.parameter_numeric, (std::vector<bool>{false, true, true}));
  std::set<std::string> keys;
  for (std::size_t i = 0; i < 12; ++i) {
    const Design& d = plan.designs[i];
    EXPECT_EQ(d.id, fmt::format("d{:02}", i + 1));
    const Scenario sc = scenario_of(d);
    const bool high = i >= 6;
    const double boot = 2.0 + 4.0 * static_cast<double>((i / 2) % 3);
    const std::uint64_t particles = i % 2 == 0 ? 100 : 200;
    EXPECT_EQ(d.parameters, (std::vector<std::string>{high ? "high" : "low", fmt::format("{}", boot), std::to_string(particles)}));
    EXPECT_DOUBLE_EQ(sc.base_power_w, high ? 50.0 : 30.0) << d.id;
    EXPECT_DOUBLE_EQ(sc.modules[0].on_power_w, high ? 9.0 : 2.0) << d.id;
    EXPECT_DOUBLE_EQ(sc.modules[0].boot_time_s, boot) << d.id;
    EXPECT_EQ(sc.particles, particles) << d.id;
    // What no axis sets stays the base's.
    const Scenario base = load_scenario(kTiny);
    EXPECT_DOUBLE_EQ(sc.modules[0].boot_energy_j, base.modules[0].boot_energy_j);
    EXPECT_EQ(sc.waypoints.size(), base.waypoints.size());
    EXPECT_EQ(sc.seed, base.seed);
    keys.insert(d.key);
  }
  EXPECT_EQ(keys.size(), 12u) << "every design has its own key";
}

TEST(SweepSpec, RangeEndsWithinRoundingAndFixedSettingsApplyToEveryDesign) {
  const SweepPlan plan = plan_sweep(spec_of(
      "set: {abstraction.particles: 123, abstraction.seed: 9}\n"
      "axes:\n  localization_module.boot_time_s: {from: 0.1, to: 0.7, step: 0.2}\n"));
  ASSERT_EQ(plan.designs.size(), 4u);  // 0.1, 0.3, 0.5, 0.7 although 0.1 + 3 * 0.2 > 0.7 in doubles
  EXPECT_EQ(plan.designs[3].parameters[0], "0.7");
  for (const Design& d : plan.designs) {
    EXPECT_EQ(scenario_of(d).particles, 123u);
    EXPECT_EQ(scenario_of(d).seed, 9u);
  }
}

TEST(SweepSpec, ExplicitDesignsWithIdsAndTheBaseValuesOfFieldsTheyLeaveAlone) {
  const SweepPlan plan = plan_sweep(spec_of(
      "designs:\n"
      "  - {id: cheap, localization_module.on_power_w: 2}\n"
      "  - {power.base_w: 30}\n"
      "  - {}\n"));
  ASSERT_EQ(plan.designs.size(), 3u);
  EXPECT_EQ(plan.designs[0].id, "cheap");
  EXPECT_EQ(plan.designs[1].id, "d2");
  EXPECT_EQ(plan.parameter_names, (std::vector<std::string>{"localization_module.on_power_w", "power.base_w"}));
  // tiny.yaml: on_power_w 8.0, base_w 42.0.
  EXPECT_EQ(plan.designs[0].parameters, (std::vector<std::string>{"2", "42.0"}));
  EXPECT_EQ(plan.designs[1].parameters, (std::vector<std::string>{"8.0", "30"}));
  EXPECT_EQ(plan.designs[2].parameters, (std::vector<std::string>{"8.0", "42.0"}));
  EXPECT_DOUBLE_EQ(scenario_of(plan.designs[1]).base_power_w, 30.0);
}

TEST(SweepSpec, KeyFollowsWhatChangesResultsAndNotTheThreads) {
  auto key = [&](const std::string& run) {
    return plan_sweep(spec_of("axes: {power.base_w: [40]}\n" + run)).designs[0].key;
  };
  const std::string k = key("run: {runs: 100}\n");
  EXPECT_EQ(k, key("run: {runs: 100, threads: 2}\n"));
  EXPECT_NE(k, key("run: {runs: 101}\n"));
  EXPECT_NE(k, key("run: {runs: 100, figures: false}\n"));
  EXPECT_NE(k, key("run: {runs: 100, tradeoff_p_targ: 0.9}\n"));
  EXPECT_NE(k, plan_sweep(spec_of("axes: {power.base_w: [41]}\nrun: {runs: 100}\n")).designs[0].key);
  // The requirements are answered from a finished design's MDP: they do not change its key.
  EXPECT_EQ(k, key("run: {runs: 100}\nrequirements: [P_targ >= 0.5]\n"));
  // Nor does the sweep's name, written only into the resolved scenario's header comment.
  EXPECT_EQ(k, key("run: {runs: 100}\nname: renamed\n"));
}

// A field the base does not have, a list as a value and a field set twice take the tree route
// (the text written out again); the text must read back as what was checked.
TEST(SweepSpec, DesignsWrittenFromTheTreeReadBackAsChecked) {
  const SweepPlan plan = plan_sweep(spec_of(
      "set: {power.base_w: 30}\n"
      "axes:\n  abstraction.window: [2, 3]\n  power.base_w: [31]\n  objectives: [[P_targ, E_energy]]\n"));
  ASSERT_EQ(plan.designs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Scenario sc = scenario_of(plan.designs[i]);
    EXPECT_EQ(sc.window.mode, AbstractionWindow::Mode::offset);
    EXPECT_EQ(sc.window.max_offset, static_cast<int>(i) + 2);
    EXPECT_DOUBLE_EQ(sc.base_power_w, 31.0);  // the axis after `set`
    EXPECT_EQ(sc.objectives, (std::vector<std::string>{"P_targ", "E_energy"}));
  }
  // Spliced designs keep the base file's comments; trees written out do not.
  EXPECT_EQ(plan.designs[0].scenario_yaml.find("# tiny:"), std::string::npos);
  const SweepPlan spliced = plan_sweep(spec_of("axes: {power.base_w: [31]}\n"));
  EXPECT_NE(spliced.designs[0].scenario_yaml.find("# tiny:"), std::string::npos);
  EXPECT_DOUBLE_EQ(scenario_of(spliced.designs[0]).base_power_w, 31.0);
}

TEST(SweepSpec, QuotedValuesKeepTheirMeaning) {
  const SweepPlan plan = plan_sweep(spec_of("designs:\n  - {name: \"robot #1\"}\n  - {name: '[x'}\n"));
  EXPECT_EQ(scenario_of(plan.designs[0]).name, "robot #1");
  EXPECT_EQ(scenario_of(plan.designs[1]).name, "[x");
}

TEST(SweepSpec, ExplicitDesignsShowTheValueTheyRunWithIncludingSet) {
  const SweepPlan plan = plan_sweep(spec_of("set: {power.base_w: 30}\ndesigns:\n  - {power.base_w: 35}\n  - {localization_module.on_power_w: 2}\n"));
  EXPECT_EQ(plan.designs[1].parameters[0], "30");
  EXPECT_DOUBLE_EQ(scenario_of(plan.designs[1]).base_power_w, 30.0);
  EXPECT_DOUBLE_EQ(scenario_of(plan.designs[0]).base_power_w, 35.0);
}

TEST(SweepSpec, RequirementsAsListOrText) {
  const SweepSpec a = spec_of("axes: {power.base_w: [40]}\nrequirements: [P_targ >= 0.95, P_coll <= 0.02, E_duration <= 130]\n");
  const SweepSpec b = spec_of("axes: {power.base_w: [40]}\nrequirements: 'P_targ>=0.95, P_coll<=0.02,E_duration<=130'\n");
  EXPECT_EQ(a.requirements_text, "P_targ>=0.95,P_coll<=0.02,E_duration<=130");
  EXPECT_EQ(a.requirements_text, b.requirements_text);
  ASSERT_EQ(a.requirements.size(), 3u);
  EXPECT_EQ(a.requirements[1].objective, Objective::p_coll);
  EXPECT_EQ(a.requirements[1].relation, Relation::at_most);
}

TEST(SweepSpec, TheShippedExampleIsThePapersHardwareQuestion) {
  const SweepPlan plan = plan_sweep(load_sweep_spec(kSource + "/sweeps/hardware-design.yaml"));
  ASSERT_EQ(plan.designs.size(), 18u);
  std::set<std::tuple<double, double, double, double>> seen;
  for (const Design& d : plan.designs) {
    const Scenario sc = scenario_of(d);
    EXPECT_EQ(sc.particles, 2000u);
    const bool ipc2 = d.parameters[0] == "IPC2";
    EXPECT_DOUBLE_EQ(sc.modules[0].sensor.rate_hz, ipc2 ? 16.0 : 10.0);
    EXPECT_DOUBLE_EQ(sc.base_power_w, ipc2 ? 42.0 : 44.0);
    seen.insert({sc.modules[0].sensor.rate_hz, sc.base_power_w, sc.modules[0].on_power_w, sc.modules[0].boot_time_s});
  }
  EXPECT_EQ(seen.size(), 18u);
}

struct BadSweep {
  std::string what;
  std::string text;  // the sweep file; BASE stands for the tiny scenario's path
  int line;          // expected line (0: none)
  std::string field;
  std::string problem;  // a part of the message
};

class BadSweepFile : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepFile, RefusedWithFileLineFieldAndDesigns) {
  std::string text = GetParam().text;
  for (std::size_t at; (at = text.find("BASE")) != std::string::npos;) text.replace(at, 4, kTiny);
  const InputError e = error_of(text);
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), GetParam().line) << e.what();
  EXPECT_EQ(e.field(), GetParam().field) << e.what();
  EXPECT_NE(std::string(e.what()).find(GetParam().problem), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSweepFile,
    ::testing::Values(
        BadSweep{"unknown_key", "base: BASE\naxes: {power.base_w: [1]}\nrequirement: [P_targ >= 0.9]\n", 3, "requirement", "unknown key"},
        BadSweep{"no_base", "axes: {power.base_w: [1]}\n", 1, "base", "missing"},
        BadSweep{"missing_base_file", "base: /nonexistent/tiny.yaml\naxes: {power.base_w: [1]}\n", 1, "base", "not a file"},
        BadSweep{"axes_and_designs", "base: BASE\naxes: {power.base_w: [1]}\ndesigns: [{}]\n", 1, "designs", "exactly one"},
        BadSweep{"neither", "base: BASE\n", 1, "axes", "exactly one"},
        BadSweep{"not_a_field", "base: BASE\naxes:\n  power.base_w: [40]\n  localization_module.on_pwr_w: [4, 8]\n", 4,
                 "localization_module.on_pwr_w", "unknown key"},
        BadSweep{"rejected_value", "base: BASE\naxes:\n  power.base_w: [40, 41]\n  localization_module.boot_time_s: [2, -5]\n", 4,
                 "localization_module.boot_time_s", "designs d2, d4"},
        BadSweep{"rejected_variant", "base: BASE\naxes:\n  pc:\n    a: {power.base_w: 40}\n    b: {power.base_w: many}\n", 5,
                 "power.base_w", "design d2"},
        BadSweep{"path_through_a_value", "base: BASE\naxes:\n  power.base_w.extra: [1]\n", 3, "power.base_w.extra", "not a mapping"},
        BadSweep{"bad_path", "base: BASE\naxes:\n  'power..base_w': [1]\n", 3, "power..base_w", "dotted path"},
        BadSweep{"empty_axis", "base: BASE\naxes:\n  power.base_w: []\n", 3, "axes.power.base_w", "at least one"},
        BadSweep{"incomplete_range", "base: BASE\naxes:\n  power.base_w: {from: 1, to: 2}\n", 3, "axes.power.base_w", "needs all of from, to and step"},
        BadSweep{"multiline_name", "base: BASE\nname: \"a\\nb\"\naxes: {power.base_w: [1]}\n", 2, "name", "one line"},
        BadSweep{"zero_step", "base: BASE\naxes:\n  power.base_w: {from: 1, to: 2, step: 0}\n", 3, "axes.power.base_w.step", "step > 0"},
        BadSweep{"backwards_range", "base: BASE\naxes:\n  power.base_w: {from: 3, to: 2, step: 1}\n", 3, "axes.power.base_w.to", "to >= from"},
        BadSweep{"duplicate_value", "base: BASE\naxes:\n  power.base_w: [40, 40]\n", 3, "axes.power.base_w", "given twice"},
        BadSweep{"two_axes_one_field", "base: BASE\naxes:\n  power.base_w: [40]\n  pc: {a: {power.base_w: 3}}\n", 4, "axes.pc", "also sets"},
        BadSweep{"too_many", "base: BASE\naxes:\n  a.b: {from: 1, to: 1000, step: 1}\n  c.d: {from: 1, to: 1000, step: 1}\n", 3, "axes", "more than"},
        BadSweep{"bad_requirement", "base: BASE\naxes: {power.base_w: [1]}\nrequirements: [P_tar >= 0.9]\n", 3, "requirements", "unknown objective"},
        BadSweep{"zero_runs", "base: BASE\naxes: {power.base_w: [1]}\nrun:\n  runs: 0\n", 4, "run.runs", "whole number"},
        BadSweep{"bad_figures", "base: BASE\naxes: {power.base_w: [1]}\nrun: {figures: maybe}\n", 3, "run.figures", "true or false"},
        BadSweep{"duplicate_id", "base: BASE\ndesigns:\n  - {id: a}\n  - {id: a}\n", 4, "designs[1].id", "twice"},
        BadSweep{"bad_id", "base: BASE\ndesigns:\n  - {id: ../x}\n", 3, "designs[0].id", "letters"},
        BadSweep{"yaml_syntax", "base: BASE\naxes: {power.base_w: [1\n", 3, "", "YAML syntax error"}),
    [](const ::testing::TestParamInfo<BadSweep>& info) { return info.param.what; });

TEST(SweepSpec, EveryKindOfProblemIsListedNotOnlyTheFirst) {
  const InputError e = error_of("base: " + kTiny +
                                "\naxes:\n  localization_module.boot_time_s: [-1, 2]\n  power.base_w: [40, -3]\n");
  const std::string msg = e.what();
  EXPECT_EQ(e.line(), 3) << msg;  // d1's problem (boot -1) comes first
  EXPECT_NE(msg.find("also s.yaml:4"), std::string::npos) << msg;      // base_w -3 with boot 2
  EXPECT_NE(msg.find("design d4"), std::string::npos) << msg;
}

// A module of a list is named in the path: localization_modules.NAME.FIELD.
TEST(SweepSpec, ModuleFieldsAreVariedByTheModulesName) {
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t s0 = text.find("sensors:"), s1 = text.find("controller:");
  text.replace(s0, s1 - s0,
               "sensors:\n  odometry: {sigma: 0.2, rate_hz: 16}\n  gnss: {sigma: 0.3, rate_hz: 8}\n"
               "  lidar: {sigma: 0.03, rate_hz: 16}\n");
  const std::size_t m0 = text.find("localization_module:"), m1 = text.find('\n', m0);
  text.replace(m0, m1 - m0,
               "localization_modules:\n"
               "  - {name: gnss, sensors: [gnss], boot_time_s: 2, boot_energy_j: 4, on_power_w: 1.5}\n"
               "  - {name: lidar, sensors: [lidar], boot_time_s: 5, boot_energy_j: 40, on_power_w: 8}");
  const std::string base = ::testing::TempDir() + "two_modules_base.yaml";
  std::ofstream(base) << text;
  const SweepPlan plan = plan_sweep(load_sweep_spec_text(
      "base: " + base + "\naxes:\n  localization_modules.lidar.on_power_w: [4, 12]\n", "s.yaml", "."));
  ASSERT_EQ(plan.designs.size(), 2u);
  for (std::size_t d = 0; d < 2; ++d) {
    const Scenario sc = scenario_of(plan.designs[d]);
    ASSERT_EQ(sc.module_count(), 2);
    EXPECT_DOUBLE_EQ(sc.module(1).on_power_w, d == 0 ? 4.0 : 12.0);
    EXPECT_DOUBLE_EQ(sc.module(0).on_power_w, 1.5);  // the other module keeps its value
  }
  const InputError e =
      error_of("base: " + base + "\naxes:\n  localization_modules.uwb.on_power_w: [4, 12]\n");
  EXPECT_NE(std::string(e.what()).find("has no entry named uwb (it has gnss, lidar)"), std::string::npos) << e.what();
  const InputError list = error_of("base: " + base + "\naxes:\n  localization_modules.on_power_w: [4]\n");
  EXPECT_NE(std::string(list.what()).find("is a list; name one of its entries"), std::string::npos) << list.what();
}

TEST(SweepSpec, SweepFileThatIsNotAFileIsRefused) {
  EXPECT_THROW(load_sweep_spec("/nonexistent.yaml"), InputError);
  EXPECT_THROW(load_sweep_spec("/dev/zero"), InputError);
  EXPECT_THROW(load_sweep_spec(kSource), InputError);
}

}  // namespace
}  // namespace tradeoff::sweep
