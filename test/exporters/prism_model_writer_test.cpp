#include "exporters/prism_model_writer.h"

#include <gtest/gtest.h>

#include <sstream>

#include "exporters/text_format.h"
#include "golden_files.h"
#include "prism_text_parser.h"
#include "sample_mdp.h"

namespace tradeoff::exporters {
namespace {

std::string model_text(const TriangularMdp& mdp, PrismModelType type = PrismModelType::mdp) {
  std::ostringstream out;
  write_prism_model(mdp, out, type);
  return out.str();
}

TEST(PrismModelWriter, MatchesGoldenFiles) {
  const TriangularMdp mdp = test::small_mdp();
  test::expect_golden("small", "model.prism", model_text(mdp));
  test::expect_golden("small", "model-games.prism", model_text(mdp, PrismModelType::smg));
}

TEST(PrismModelWriter, HasOneCommandPerStateActionPairPlusSink) {
  const TriangularMdp mdp = test::small_mdp();
  const test::ParsedModel m = test::parse_prism_text(model_text(mdp));
  EXPECT_EQ(m.type, "mdp");
  ASSERT_TRUE(prism_model_has_sink(mdp));
  EXPECT_EQ(m.commands.size(), mdp.choice_count() + 1);  // + SINK's self-loop
  EXPECT_EQ(m.range_max, static_cast<long>(mdp.state_count()));
  EXPECT_EQ(m.init, 0);
  EXPECT_EQ(m.constants.at("COLL"), static_cast<long>(mdp.coll()));
  EXPECT_EQ(m.constants.at("TARG"), static_cast<long>(mdp.targ()));
  EXPECT_EQ(m.constants.at("FREE"), static_cast<long>(mdp.free()));
  EXPECT_EQ(m.constants.at("SINK"), static_cast<long>(mdp.state_count()));
  // Commands in the MDP's order: state by state, choice by choice, same labels and targets.
  std::size_t k = 0;
  for (StateId s = 0; s < mdp.state_count(); ++s)
    for (const Choice& c : mdp.state(s).choices) {
      const test::ParsedCommand& cmd = m.commands.at(k++);
      EXPECT_EQ(cmd.state, static_cast<long>(s));
      EXPECT_EQ(cmd.label, action_name(c.action));
      if (c.action == Action::stay) {
        ASSERT_EQ(cmd.updates.size(), 1u);
        EXPECT_EQ(cmd.updates[0].target, static_cast<long>(mdp.state_count()));  // to SINK
        continue;
      }
      ASSERT_EQ(cmd.updates.size(), c.transitions.size());
      for (std::size_t t = 0; t < c.transitions.size(); ++t) {
        EXPECT_EQ(cmd.updates[t].target, static_cast<long>(c.transitions[t].target));
        const auto& p = cmd.updates[t].p;
        EXPECT_EQ(p.num * static_cast<std::int64_t>(mdp.particles()),
                  static_cast<std::int64_t>(c.transitions[t].count) * p.den);
      }
    }
  EXPECT_TRUE(m.commands.back().self_loop_true);
  EXPECT_EQ(m.commands.back().state, static_cast<long>(mdp.state_count()));
}

TEST(PrismModelWriter, EveryDistributionSumsToExactlyOne) {
  const test::ParsedModel m = test::parse_prism_text(model_text(test::small_mdp()));
  for (const auto& cmd : m.commands) {
    if (cmd.self_loop_true) continue;
    test::Fraction sum;
    for (const auto& u : cmd.updates) sum += u.p;
    EXPECT_TRUE(sum.is_one()) << "state " << cmd.state << " [" << cmd.label << "] sums to " << sum.num << "/"
                              << sum.den;
  }
}

TEST(PrismModelWriter, LabelsAndRewardStructuresCarryTheMdpValues) {
  const TriangularMdp mdp = test::small_mdp();
  const test::ParsedModel m = test::parse_prism_text(model_text(mdp));
  EXPECT_EQ(m.labels.at("coll"), "s=COLL");
  EXPECT_EQ(m.labels.at("targ"), "s=TARG");
  EXPECT_EQ(m.labels.at("free"), "s=FREE");
  for (const char* r : {"energy", "energy_loc", "duration", "targ_r", "coll_r"})
    EXPECT_TRUE(m.rewards.count(r)) << r;
  for (StateId s = 0; s < mdp.state_count(); ++s)
    for (const Choice& c : mdp.state(s).choices) {
      const std::pair<std::string, long> key{action_name(c.action), static_cast<long>(s)};
      auto value = [&](const char* r) {
        auto it = m.rewards.at(r).find(key);
        return it == m.rewards.at(r).end() ? 0.0 : it->second;
      };
      EXPECT_EQ(value("energy"), c.energy_j);  // exact: shortest round-trip decimals
      EXPECT_EQ(value("energy_loc"), c.energy_loc_j);
      EXPECT_EQ(value("duration"), c.duration_s);
    }
  ASSERT_EQ(m.rewards.at("targ_r").size(), 1u);
  EXPECT_EQ(m.rewards.at("targ_r").begin()->first, (std::pair<std::string, long>{"stay", static_cast<long>(mdp.targ())}));
  EXPECT_EQ(m.rewards.at("targ_r").begin()->second, 1.0);
  ASSERT_EQ(m.rewards.at("coll_r").size(), 1u);
  EXPECT_EQ(m.rewards.at("coll_r").begin()->first, (std::pair<std::string, long>{"stay", static_cast<long>(mdp.coll())}));
}

TEST(PrismModelWriter, GameHasOnePlayerOwningEveryUsedAction) {
  const test::ParsedModel m = test::parse_prism_text(model_text(test::small_mdp(), PrismModelType::smg));
  EXPECT_EQ(m.type, "smg");
  EXPECT_EQ(m.players, (std::vector<std::string>{"mission", "[on]", "[off]", "[sbo]", "[end]", "[stay]"}));
}

TEST(PrismModelWriter, HeaderNamesScenarioParticlesAndIndexMeaning) {
  const std::string text = model_text(test::small_mdp());
  EXPECT_NE(text.find("small-hand-built"), std::string::npos);
  EXPECT_NE(text.find("0123456789abcdef"), std::string::npos);
  EXPECT_NE(text.find("N = 10 particles"), std::string::npos);
  EXPECT_NE(text.find("seed 7"), std::string::npos);
  EXPECT_NE(text.find("s = i(i+1)/2 + j is s_i^j"), std::string::npos);
  EXPECT_NE(text.find("// s=4  s_2^1: decision point 2, last localized at waypoint 1 (last waypoint); reached by no particle"),
            std::string::npos);
}

TEST(PrismModelWriter, GeneralMdpUsesDecimalProbabilitiesAndUniqueLabels) {
  std::vector<MdpState> states(3);
  states[0].choices = {test::make_choice(Action::end, {{1, 1}, {2, 2}}, 1.5, 0, 0, 3),
                       test::make_choice(Action::end, {{2, 3}}, 2.0, 0, 0, 3)};
  states[1].kind = StateKind::targ;
  states[1].choices = {test::make_choice(Action::stay, {{1, 3}}, 0, 0, 0, 3)};
  states[2].kind = StateKind::coll;
  states[2].choices = {test::make_choice(Action::stay, {{2, 3}}, 0, 0, 0, 3)};
  for (auto& st : states)
    for (auto& c : st.choices)
      for (auto& t : c.transitions) t.count = 0;
  const TriangularMdp mdp = TriangularMdp::general(states, 0);
  const std::string text = model_text(mdp);
  EXPECT_NE(text.find("[end_0] s=0 -> 0.3333333333333333 : (s'=TARG) + 0.6666666666666666 : (s'=COLL);"),
            std::string::npos) << text;
  EXPECT_NE(text.find("[end_1] s=0 : 2;"), std::string::npos);
  EXPECT_NE(text.find("label \"free\" = false;"), std::string::npos);
}

}  // namespace
}  // namespace tradeoff::exporters
