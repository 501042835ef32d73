#include "abstraction/mdp_json.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/input_error.h"

namespace tradeoff {
namespace {

TriangularMdp small_mdp() {
  TriangularMdp m(1, 4);
  m.state(0).choices.push_back(Choice{Action::on, {{m.decision_state(1, 1), 3, 0.75}, {m.coll(), 1, 0.25}}, 10.5, 2.25, 0.1});
  m.state(0).choices.push_back(Choice{Action::off, {{m.decision_state(1, 0), 4, 1.0}}, 1.0 / 3.0, 0, 0.2});
  m.state(1).choices.push_back(Choice{Action::end, {{m.targ(), 1, 0.25}, {m.free(), 3, 0.75}}});
  m.state(2).choices.push_back(Choice{Action::end, {{m.targ(), 4, 1.0}}});
  m.state(0).reached = 4;
  m.state(1).reached = 4;
  m.state(2).reached = 3;
  m.provenance().scenario_name = "small";
  m.provenance().law_duration_s = {1.5};
  // on: the survivors' mean energy 12, the collided robot's 6 (0.75 * 12 + 0.25 * 6 = 10.5).
  m.state(0).choices[0].spread = RewardSpread{{{12.0, 3.0, 0.1}, {6.0, 0.0, 0.1}}, {1.25, 0.5, 0.0}, {20.0, 5.0, 1.0}};
  return m;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string reader_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_mdp_json(in, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MdpJson, RoundTripsExactly) {
  const TriangularMdp m = small_mdp();
  std::ostringstream a;
  write_mdp_json(m, a);
  std::istringstream in(a.str());
  const TriangularMdp back = read_mdp_json(in, "mem");
  std::ostringstream b;
  write_mdp_json(back, b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(back.state(0).choices[1].energy_j, 1.0 / 3.0);
  EXPECT_EQ(back.provenance().law_duration_s, std::vector<double>{1.5});
  ASSERT_TRUE(back.state(0).choices[0].spread.has_value());
  EXPECT_EQ(back.state(0).choices[0].spread->outcome_mean[1][0], 6.0);
  EXPECT_EQ(back.state(0).choices[0].spread->within_sd[1], 0.5);
  EXPECT_FALSE(back.state(0).choices[1].spread.has_value());
  EXPECT_NE(a.str().find("\"version\": 2"), std::string::npos);
}

TEST(MdpJson, ReadsVersionOneWithoutTheSpread) {
  std::ostringstream a;
  write_mdp_json(small_mdp(), a);
  // A version-1 file has no spread; a stray one there is ignored, as version 1 defines no such key.
  const std::string v1 = replace_once(a.str(), "\"version\": 2", "\"version\": 1");
  std::istringstream in(v1);
  const TriangularMdp back = read_mdp_json(in, "v1.json");
  EXPECT_FALSE(back.state(0).choices[0].spread.has_value());
  EXPECT_EQ(back.state(0).choices[0].energy_j, 10.5);
  EXPECT_NE(reader_error(replace_once(a.str(), "\"version\": 2", "\"version\": 4")).find("expected 1, 2 or 3"),
            std::string::npos);
}

TEST(MdpJson, RejectsASpreadThatDoesNotFitItsChoice) {
  std::ostringstream a;
  write_mdp_json(small_mdp(), a);
  const std::string good = a.str();
  // Means that do not average to the choice's reward.
  std::string e = reader_error(replace_once(good, "12.0", "13.0"));
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  EXPECT_NE(e.find("states[0].choices[0].spread.outcome_mean"), std::string::npos) << e;
  EXPECT_NE(e.find("not to energy_j"), std::string::npos) << e;
  // A negative deviation.
  ASSERT_EQ(good.find("1.25"), good.rfind("1.25"));
  e = reader_error(replace_once(good, "1.25", "-1.25"));
  EXPECT_NE(e.find("within_sd[0]"), std::string::npos) << e;
  // One mean for two transitions.
  e = reader_error(replace_once(good, "\"outcome_mean\": [", "\"outcome_mean\": [[1, 1, 1]], \"x\": ["));
  EXPECT_NE(e.find("one [energy_j, energy_loc_j, duration_s] per transition"), std::string::npos) << e;
}

TEST(MdpJson, RejectsCountsThatDoNotSumToN) {
  TriangularMdp m = small_mdp();
  m.state(0).choices[1].transitions[0].count = 3;  // the writer does not check; the reader must
  std::ostringstream a;
  write_mdp_json(m, a);
  std::istringstream in(a.str());
  try {
    read_mdp_json(in, "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sum to 3"), std::string::npos) << e.what();
  }
}

TEST(MdpJson, RejectsGarbageAndWrongFormat) {
  std::istringstream garbage("{not json");
  EXPECT_THROW(read_mdp_json(garbage, "g.json"), InputError);
  std::istringstream other(R"({"format": "something-else", "version": 1})");
  EXPECT_THROW(read_mdp_json(other, "o.json"), InputError);
  std::istringstream missing(R"({"format": "tradeoff-mdp", "version": 1, "waypoints": 1, "particles": 4, "states": []})");
  EXPECT_THROW(read_mdp_json(missing, "m.json"), InputError);
}

}  // namespace
}  // namespace tradeoff
