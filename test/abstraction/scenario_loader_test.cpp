#include "abstraction/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "common/input_error.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;

TEST(ScenarioLoader, ReadsTheFixture) {
  const Scenario sc = load_scenario_text(scenario_yaml(), "fixture.yaml");
  EXPECT_EQ(sc.name, "fixture");
  EXPECT_EQ(sc.model, RobotModel::unicycle);
  EXPECT_EQ(sc.waypoint_count(), 3);
  EXPECT_DOUBLE_EQ(sc.modules[0].sensor.sigma, 0.03);
  EXPECT_EQ(sc.particles, 200u);
  EXPECT_EQ(sc.objectives.size(), 3u);
  EXPECT_EQ(sc.source_hash.size(), 16u);
  EXPECT_EQ(sc.covariance, CovarianceModel::per_particle);
  EXPECT_EQ(sc.belief, BeliefModel::nominal);
}

TEST(ScenarioLoader, ReadsTheBeliefModel) {
  const Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{belief: on-chain}"}}), "f.yaml");
  EXPECT_EQ(sc.belief, BeliefModel::on_chain);
  EXPECT_STREQ(belief_model_name(sc.belief), "on-chain");
}

TEST(ScenarioLoader, ReadsTheCovarianceModel) {
  const Scenario sc = load_scenario_text(scenario_yaml({{"abstraction", "{covariance: shared}"}}), "f.yaml");
  EXPECT_EQ(sc.covariance, CovarianceModel::shared);
  EXPECT_STREQ(covariance_model_name(sc.covariance), "shared");
  EXPECT_EQ(load_scenario_text(scenario_yaml({{"abstraction", "{covariance: per-particle}"}}), "f.yaml").covariance,
            CovarianceModel::per_particle);
}

// `measures` names components by the model's names, in any order; a sigma list goes with it entry
// by entry; without `measures` the sensor measures every component with its one sigma.
TEST(ScenarioLoader, ReadsWhatASensorMeasures) {
  const Scenario sc = load_scenario_text(
      scenario_yaml({{"odometry", "{sigma: [0.05, 0.01], rate_hz: 16, measures: [theta, v]}"},
                     {"localization", "{sigma: 0.03, rate_hz: 16, measures: [x2, x1]}"}}),
      "f.yaml");
  EXPECT_EQ(sc.odometry.measures, (std::vector<int>{3, 2}));
  EXPECT_EQ(sc.odometry.component_sigma, (std::vector<double>{0.05, 0.01}));
  EXPECT_EQ(sc.modules[0].sensor.measures, (std::vector<int>{1, 0}));
  EXPECT_TRUE(sc.modules[0].sensor.component_sigma.empty());
  EXPECT_DOUBLE_EQ(sc.modules[0].sensor.sigma, 0.03);
  const Scenario plain = load_scenario_text(scenario_yaml(), "f.yaml");
  EXPECT_TRUE(plain.odometry.measures.empty());
  EXPECT_TRUE(plain.odometry.component_sigma.empty());
  // A sigma list without measures lists every component in the model's order.
  const Scenario listed = load_scenario_text(
      scenario_yaml({{"odometry", "{sigma: [0.1, 0.2, 0.3, 0.4], rate_hz: 16}"}}), "f.yaml");
  EXPECT_EQ(listed.odometry.measures, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(listed.odometry.component_sigma, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
}

// The one-sensor parser other sections reuse: the path it is given names the fields.
TEST(ScenarioLoader, LoadSensorNamesItsOwnPath) {
  const YAML::Node node = YAML::Load("{sigma: 0.5, rate_hz: 2, measures: [x1, x2]}");
  const Sensor s = load_sensor(node, "modules[0].sensors[1]", RobotModel::rover, "m.yaml");
  EXPECT_EQ(s.measures, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(s.sigma, 0.5);
  EXPECT_DOUBLE_EQ(s.rate_hz, 2.0);
  try {
    load_sensor(YAML::Load("{sigma: 0.5, rate_hz: 2, measures: [x3]}"), "modules[0].sensors[1]", RobotModel::rover,
                "m.yaml");
    FAIL() << "accepted x3";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "modules[0].sensors[1].measures[0]");
    EXPECT_NE(std::string(e.what()).find("(model rover)"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLoader, LoadsEveryShippedScenario) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scenario(e.path().string()));
    ++count;
  }
  EXPECT_GE(count, 1);
}

struct BadCase {
  std::string name;
  std::map<std::string, std::string> over;
  std::string field;    // expected in the message
  std::string problem;  // expected in the message
  int line;             // expected line, 0 = do not check
};

class ScenarioLoaderBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioLoaderBadInput, NamesFileLineFieldAndExpectation) {
  const BadCase& c = GetParam();
  try {
    load_scenario_text(scenario_yaml(c.over), "bad.yaml");
    FAIL() << "accepted bad input " << c.name;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << msg;
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << msg;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioLoaderBadInput,
    ::testing::Values(
        BadCase{"unknown_model", {{"model", "tank"}}, "model", "expected one of unicycle", 2},
        BadCase{"negative_dt", {{"dt", "-0.1"}}, "dt_s", "positive", 3},
        BadCase{"nan_sigma", {{"sigma_w", ".nan"}}, "process_noise.sigma_w", "finite", 5},
        BadCase{"inf_sigma", {{"sigma_w", ".inf"}}, "process_noise.sigma_w", "finite", 5},
        BadCase{"string_sigma", {{"sigma_w", "small"}}, "process_noise.sigma_w", "expected a number", 5},
        BadCase{"zero_rate", {{"odometry", "{sigma: 0.2, rate_hz: 0}"}}, "sensors.odometry.rate_hz", "positive", 7},
        BadCase{"missing_sigma", {{"localization", "{rate_hz: 16}"}}, "sensors.localization.sigma", "missing", 8},
        BadCase{"typo_key", {{"odometry", "{sigma: 0.2, rate_hz: 16, ratehz: 3}"}}, "sensors.odometry.ratehz", "unknown key", 7},
        BadCase{"dt_too_large", {{"dt", "0.1"}}, "dt_s", "smaller than the odometry sensor period", 3},
        BadCase{"two_vertex_polygon", {{"obstacles", "[{polygon: [[1, 1], [2, 2]]}]"}}, "workspace.obstacles[0].polygon", "at least 3 vertices", 0},
        BadCase{"bowtie", {{"obstacles", "[{polygon: [[5, 5], [6, 6], [6, 5], [5, 6]]}]"}}, "workspace.obstacles[0].polygon", "self-intersecting", 0},
        BadCase{"zero_area", {{"obstacles", "[{polygon: [[5, 5], [6, 6], [7, 7]]}]"}}, "workspace.obstacles[0].polygon", "zero area", 0},
        BadCase{"waypoint_in_obstacle", {{"waypoints", "[[2.0, 1.6], [3.0, 1.8], [4.0, 3.0]]"}}, "trajectory.waypoints[1]", "inside obstacle workspace.obstacles[0] 'block' (line ", 0},
        BadCase{"waypoint_outside", {{"waypoints", "[[2.0, 1.6], [11.0, 2.4], [4.0, 3.0]]"}}, "trajectory.waypoints[1]", "outside the workspace bounds", 0},
        BadCase{"target_misses_last", {{"target", "[[8, 8], [9, 8], [9, 9], [8, 9]]"}}, "workspace.target", "contain the last waypoint", 0},
        BadCase{"no_waypoints", {{"waypoints", "[]"}}, "trajectory.waypoints", "non-empty", 0},
        BadCase{"short_initial_state", {{"initial_state", "[1.0, 1.0]"}}, "trajectory.initial_state", "full state", 0},
        BadCase{"zero_particles", {{"abstraction", "{particles: 0}"}}, "abstraction.particles", "positive integer", 0},
        BadCase{"huge_particles", {{"abstraction", "{particles: 99999999999999}"}}, "abstraction.particles", "at most", 0},
        BadCase{"fraction_particles", {{"abstraction", "{particles: 10.5}"}}, "abstraction.particles", "positive integer", 0},
        BadCase{"bad_objective", {{"objectives", "[P_targ, energy]"}}, "objectives[1]", "expected one of P_targ", 0},
        BadCase{"one_objective", {{"objectives", "[P_targ]"}}, "objectives", "2 to 4", 0},
        BadCase{"unknown_top_key", {{"extra", "particle: 3\n"}}, "particle", "unknown key", 0},
        BadCase{"rover_block_on_unicycle", {{"extra", "rover: {max_speed_mps: 1}\n"}}, "rover", "only allowed with model: rover", 0},
        BadCase{"missing_power", {{"power", "{}"}}, "power.base_w", "missing", 0},
        // measures / sigma lists (sensor lines: odometry 7, localization 8)
        BadCase{"measures_unknown_component", {{"odometry", "{sigma: 0.2, rate_hz: 16, measures: [x1, y]}"}},
                "sensors.odometry.measures[1]", "unknown state component 'y'; expected one of x1, x2, v, theta (model unicycle)", 7},
        BadCase{"measures_unicycle_name_on_linear", {{"model", "linear2d"}, {"initial_state", "[1.0, 1.0]"},
                                                     {"localization", "{sigma: 0.03, rate_hz: 16, measures: [x1, theta]}"}},
                "sensors.localization.measures[1]", "expected one of x1, x2 (model linear2d)", 8},
        BadCase{"measures_duplicate", {{"localization", "{sigma: 0.03, rate_hz: 16, measures: [x1, x2, x1]}"}},
                "sensors.localization.measures[2]", "x1 is listed twice", 8},
        BadCase{"measures_empty", {{"odometry", "{sigma: 0.2, rate_hz: 16, measures: []}"}},
                "sensors.odometry.measures", "expected a non-empty list of state components from x1, x2, v, theta", 7},
        BadCase{"measures_not_a_list", {{"odometry", "{sigma: 0.2, rate_hz: 16, measures: x1}"}},
                "sensors.odometry.measures", "non-empty list", 7},
        BadCase{"sigma_list_too_short", {{"odometry", "{sigma: [0.2], rate_hz: 16, measures: [v, theta]}"}},
                "sensors.odometry.sigma", "a list of 1 values for the 2 measured components [v, theta]; expected one positive number per entry of sensors.odometry.measures", 7},
        BadCase{"sigma_list_without_measures", {{"localization", "{sigma: [0.1, 0.1], rate_hz: 16}"}},
                "sensors.localization.sigma", "the model's components x1, x2, v, theta", 8},
        BadCase{"sigma_list_entry_negative", {{"odometry", "{sigma: [0.2, -0.1], rate_hz: 16, measures: [v, theta]}"}},
                "sensors.odometry.sigma[1]", "positive", 7},
        BadCase{"sensor_typo_measure", {{"odometry", "{sigma: 0.2, rate_hz: 16, measure: [v]}"}},
                "sensors.odometry.measure", "unknown key; expected one of: sigma, rate_hz, measures", 7},
        BadCase{"syntax_error", {{"waypoints", "[[2.0, 1.6], [3.0, 2.4"}}, "", "YAML syntax error", 0}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

// The size limit holds for text as for files (a fuzzer's amplified 20 MB scenario took 20 s in the
// YAML parser before): a valid scenario padded by a comment to one byte over 1 MiB is refused.
TEST(ScenarioLoader, TextAboveTheSizeLimitIsRefusedBeforeParsing) {
  const std::string yaml = scenario_yaml();
  EXPECT_NO_THROW(load_scenario_text(yaml, "s.yaml"));
  std::string padded = yaml + "# ";
  padded.resize(kMaxScenarioBytes + 1, 'x');
  try {
    load_scenario_text(padded, "s.yaml");
    ADD_FAILURE() << "a text above the limit was parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 1 MiB"), std::string::npos) << e.what();
  }
  padded.resize(kMaxScenarioBytes);
  EXPECT_NO_THROW(load_scenario_text(padded, "s.yaml"));
}

TEST(ScenarioLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), InputError);
}

}  // namespace
}  // namespace tradeoff
