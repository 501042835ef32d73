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
  return m;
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
