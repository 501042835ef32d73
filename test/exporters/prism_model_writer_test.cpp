#include "exporters/prism_model_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "exporters/state_formulas.h"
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

// Evaluates waypoint_formula's text, "s>=COLL ? -1 : T" with T = "(s<N ? T : T)" | "N", for one s.
long evaluate_waypoint_formula(const std::string& text, long s, long coll) {
  const std::string head = "s>=COLL ? -1 : ";
  if (text.rfind(head, 0) != 0) throw std::runtime_error("unexpected formula: " + text.substr(0, 40));
  if (s >= coll) return -1;
  std::size_t at = head.size();
  auto expect = [&](const std::string& t) {
    if (text.compare(at, t.size(), t) != 0) throw std::runtime_error("expected " + t + " at " + std::to_string(at));
    at += t.size();
  };
  auto number = [&] {
    std::size_t used = 0;
    const long v = std::stol(text.substr(at), &used);
    at += used;
    return v;
  };
  std::function<long(bool)> term = [&](bool live) -> long {
    if (text[at] != '(') return number();
    expect("(s<");
    const long bound = number();
    expect(" ? ");
    const long then_value = term(live && s < bound);
    expect(" : ");
    const long else_value = term(live && s >= bound);
    expect(")");
    return s < bound ? then_value : else_value;
  };
  const long v = term(true);
  if (at != text.size()) throw std::runtime_error("trailing text in the formula");
  return v;
}

// wp gives every decision state its i and the absorbing states -1, also for a 300-waypoint
// triangle, and its nesting stays logarithmic (the depth PRISM's parser recurses into).
TEST(StateFormulas, WaypointFormulaGivesEachStateItsDecisionPoint) {
  const TriangularMdp small = test::small_mdp();
  EXPECT_EQ(waypoint_formula(small), "s>=COLL ? -1 : (s<1 ? 0 : (s<3 ? 1 : 2))");
  for (int n : {1, 2, 5, 17, 300}) {
    const TriangularMdp mdp(n, 10);
    const std::string f = waypoint_formula(mdp);
    for (StateId s = 0; s < mdp.state_count() + 1; ++s) {  // + 1: SINK
      const long expected = s < mdp.state_count() ? mdp.state(s).i : -1;
      ASSERT_EQ(evaluate_waypoint_formula(f, s, static_cast<long>(mdp.coll())), expected) << "n=" << n << " s=" << s;
    }
    int depth = 0, most = 0;
    for (char c : f) most = std::max(most, depth += c == '(' ? 1 : c == ')' ? -1 : 0);
    EXPECT_LE(most, static_cast<int>(std::ceil(std::log2(n + 1.0))) + 1) << "n=" << n;
  }
}

TEST(StateFormulas, ModelHasTheFormulasAndLabelsAndStillOneVariable) {
  const TriangularMdp mdp = test::small_mdp();
  const std::string text = model_text(mdp);
  EXPECT_NE(text.find("formula wp = " + waypoint_formula(mdp) + ";\n"), std::string::npos);
  EXPECT_NE(text.find("formula lastloc = wp<0 ? -1 : s - floor(wp*(wp+1)/2);\n"), std::string::npos);
  const test::ParsedModel m = test::parse_prism_text(text);
  EXPECT_EQ(m.labels.at("localized"), "wp>=0 & lastloc=wp");
  EXPECT_EQ(m.labels.at("done"), "s=COLL | s=TARG | s=FREE");
  // The states and transitions are untouched: one variable over the same range, one command per
  // state-action pair plus SINK's loop (HasOneCommandPerStateActionPairPlusSink checks each).
  const std::string module = text.substr(text.find("module mission"), text.find("endmodule") - text.find("module mission"));
  EXPECT_EQ(std::count(module.begin(), module.end(), ':') - std::count(module.begin(), module.end(), '?'),
            static_cast<long>(std::count(module.begin(), module.end(), ':')));  // no conditional in the module
  EXPECT_EQ(m.range_max, static_cast<long>(mdp.state_count()));
  EXPECT_EQ(m.commands.size(), mdp.choice_count() + 1);
  EXPECT_EQ(module.find("wp"), std::string::npos);
  // sched is defined, so that PRISM refuses -const sched=K on this file.
  EXPECT_EQ(m.constants.at("sched"), 0);
}

// A schedule that takes choice `pick` everywhere (the last choice when a state has fewer).
FixedSchedule taking(const TriangularMdp& mdp, std::size_t pick, const std::string& name) {
  FixedSchedule f{name, {}};
  for (const MdpState& st : mdp.states()) {
    f.probability.emplace_back(st.choices.size(), 0.0);
    f.probability.back()[std::min(pick, st.choices.size() - 1)] = 1.0;
  }
  return f;
}

TEST(ScheduleModel, EachScheduleEnablesOneStepPerStateWithTheWeightedDistribution) {
  const TriangularMdp mdp = test::small_mdp();
  FixedSchedule mixed = taking(mdp, 0, "mixed");
  const StateId s0 = mdp.initial();  // s_0^0: on or off
  ASSERT_EQ(mdp.state(s0).choices.size(), 2u);
  mixed.probability[s0] = {0.25, 0.75};
  const std::vector<FixedSchedule> schedules = {taking(mdp, 0, "first"), taking(mdp, 1, "second"), mixed};
  std::ostringstream out;
  write_schedule_model(mdp, schedules, out);
  const std::string text = out.str();
  EXPECT_EQ(text.find("mdp\n"), std::string::npos);
  EXPECT_NE(text.find("\ndtmc\n"), std::string::npos);
  EXPECT_NE(text.find("const int sched;"), std::string::npos);
  EXPECT_NE(text.find("s : [0..(sched>=1 & sched<=SCHEDULES ? SINK : -1)] init 0;"), std::string::npos);
  EXPECT_NE(text.find("const int SCHEDULES = 3;"), std::string::npos);
  // For each sched value, every decision state has exactly one enabled command.
  std::istringstream in(text);
  std::map<std::pair<long, int>, int> enabled;  // (state, sched) -> commands
  const std::regex command(R"(^\s*\[(\w+)\]\s+s=(\w+)(?: & (.*?))? -> .*;.*$)");
  bool in_module = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "module mission") in_module = true;
    if (line == "endmodule") in_module = false;
    std::smatch r;
    if (!in_module || !std::regex_match(line, r, command) || r[2] == "SINK" || !std::isdigit(r[2].str()[0])) continue;
    const long s = std::stol(r[2]);
    for (int k = 1; k <= 3; ++k) {
      const std::string g = r[3];
      const bool on = g.empty() || g == "sched=" + std::to_string(k) ||
                      g.find("sched=" + std::to_string(k) + " ") != std::string::npos ||
                      g.find("sched=" + std::to_string(k) + ")") != std::string::npos;
      enabled[{s, k}] += on;
    }
  }
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    if (mdp.state(s).kind != StateKind::decision) continue;
    for (int k = 1; k <= 3; ++k) EXPECT_EQ((enabled[{static_cast<long>(s), k}]), 1) << "s=" << s << " sched=" << k;
  }
  // The randomized step at s_0^0 (on: 9 to s_1^1, 1 to coll; off: 8 to s_1^0, 2 to coll, of 10):
  // each outcome weighted by the schedule's probability of its action, coll's two terms summed.
  EXPECT_NE(text.find("  [mix]  s=0 & sched=3 -> 0.75*8/10 : (s'=1) + 0.25*9/10 : (s'=2) + "
                      "(0.25*1/10 + 0.75*2/10) : (s'=COLL);  // mixed: on 0.25, off 0.75\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("  [mix]  s=0 & sched=3 : 0.25*520.5 + 0.75*168.1;\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  [on]   s=0 & sched=1 -> 9/10 : (s'=2) + 1/10 : (s'=COLL);"), std::string::npos) << text;
  EXPECT_NE(text.find("  [off]  s=0 & sched=2 -> 8/10 : (s'=1) + 2/10 : (s'=COLL);"), std::string::npos) << text;
  // s_1^1 (on, off): first and mixed take on there, second takes off.
  EXPECT_NE(text.find("  [on]   s=2 & (sched=1 | sched=3) -> 1 : (s'=5);"), std::string::npos) << text;
  // A single schedule defines sched, so that PRISM refuses any other value.
  std::ostringstream one;
  write_schedule_model(mdp, {schedules[0]}, one, /*selectable=*/false);
  EXPECT_NE(one.str().find("const int sched = 1;"), std::string::npos);
  EXPECT_EQ(one.str().find(" & sched="), std::string::npos);  // no guard: all (one) schedules take it
  EXPECT_THROW(write_schedule_model(mdp, {}, one), std::invalid_argument);
  EXPECT_THROW(write_schedule_model(mdp, schedules, one, /*selectable=*/false), std::invalid_argument);
}

}  // namespace
}  // namespace tradeoff::exporters
