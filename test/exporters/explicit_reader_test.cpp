#include "exporters/explicit_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "common/input_error.h"
#include "exporters/explicit_writer.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "reference_values.h"

namespace tradeoff::exporters {
namespace {

using ::testing::HasSubstr;

const std::string kFixtures = std::string(TRADEOFF_SOURCE_DIR) + "/test/exporters/prism-fixtures/";

TEST(ExplicitReader, ReadsPrismsOwnExportOfTheTinyModel) {
  ExplicitReadInfo info;
  const TriangularMdp mdp = read_explicit_model(kFixtures + "tiny.tra", &info);
  EXPECT_EQ(mdp.state_count(), 7u);
  EXPECT_EQ(mdp.choice_count(), 10u);
  EXPECT_EQ(mdp.initial(), 0u);
  EXPECT_EQ(mdp.coll(), 3u);
  EXPECT_EQ(mdp.targ(), 4u);
  EXPECT_EQ(mdp.free(), mdp.state_count());  // no "free" label in tiny.nm
  EXPECT_EQ(info.trew_paths.size(), 4u);
  EXPECT_EQ(info.rewards_read, std::vector<std::string>{"energy"});
  EXPECT_EQ(info.rewards_ignored, (std::vector<std::string>{"time", "targ_r", "coll_r"}));
  // PRISM's choice order (state 0: safe, then fast) and its action names are kept.
  EXPECT_EQ(info.action_names[0], (std::vector<std::string>{"safe", "fast"}));
  EXPECT_EQ(mdp.state(0).choices[0].energy_j, 3.0);
  EXPECT_EQ(mdp.state(0).choices[1].energy_j, 1.0);
  EXPECT_EQ(mdp.state(1).choices[0].energy_j, 1.5);  // careful
  EXPECT_EQ(mdp.state(2).choices[0].energy_j, 0.5);  // wait
  EXPECT_EQ(mdp.state(6).choices[0].action, Action::end);  // "end" is one of ours
  EXPECT_EQ(mdp.state(0).choices[0].action, Action::end);  // "safe" is not: mapped, name kept
  EXPECT_EQ(mdp.state(0).choices[1].transitions[1].probability, 0.1);
  // The answers PRISM gives (fixture README): Pmax targ 0.98, Pmin coll 0, min energy 1.9.
  EXPECT_NEAR(test::optimal_value(mdp, mdp.targ(), test::Optimum::max), 0.98, 1e-12);
  EXPECT_NEAR(test::optimal_value(mdp, mdp.coll(), test::Optimum::min), 0.0, 1e-12);
  EXPECT_NEAR(test::optimal_value(mdp, mdp.state_count(), test::Optimum::min, test::energy_of), 1.9, 1e-12);
}

TEST(ExplicitReader, AcceptsThePrefixWithoutExtension) {
  EXPECT_EQ(read_explicit_model(kFixtures + "tiny").state_count(), 7u);
}

const char* kLab = "# Labels\n0=\"init\" 1=\"deadlock\" 2=\"coll\" 3=\"targ\"\n0: 0\n1: 3\n2: 2\n";

std::string error_of(const std::string& tra, const std::string& lab = kLab, const std::string& trew = "") {
  std::istringstream t(tra), l(lab), r(trew);
  ExplicitSources src{&t, "bad.tra", &l, "bad.lab", {}};
  if (!trew.empty()) src.trew.push_back({&r, "bad-energy.trew"});
  try {
    read_explicit_model(src);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Our explicit files of a two-module MDP: the actions on_NAME / sbo_NAME read back as on / sbo
// (the labels kept), and the model read has the same Pareto front.
TEST(ExplicitReader, ReadsBackAnExportWithSeveralModules) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(5, 6));
  std::stringstream tra, lab, energy, loc, duration;
  write_explicit_tra(mdp, tra);
  write_explicit_lab(mdp, lab);
  write_explicit_trew(mdp, RewardKind::energy, energy);
  write_explicit_trew(mdp, RewardKind::energy_loc, loc);
  write_explicit_trew(mdp, RewardKind::duration, duration);
  ExplicitSources src{&tra, "m.tra", &lab, "m.lab", {{&energy, "m-energy.trew"}, {&loc, "m-energy_loc.trew"},
                                                      {&duration, "m-duration.trew"}}};
  ExplicitReadInfo info;
  const TriangularMdp back = read_explicit_model(src, &info);
  ASSERT_EQ(back.state_count(), mdp.state_count());
  EXPECT_EQ(info.action_names[0], (std::vector<std::string>{"on_gnss", "on_lidar", "off"}));
  const StateId s21 = mdp.decision_state(2, 1, 1);  // s_2^{1,lidar}: off, sbo_gnss, sbo_lidar (where they fit)
  ASSERT_EQ(info.action_names[s21].size(), mdp.state(s21).choices.size());
  for (std::size_t c = 0; c < mdp.state(s21).choices.size(); ++c) {
    EXPECT_EQ(back.state(s21).choices[c].action, mdp.state(s21).choices[c].action) << info.action_names[s21][c];
    const std::string label = mdp.action_label(mdp.state(s21).choices[c]);
    EXPECT_EQ(info.action_names[s21][c], label == "off" ? "off" : "sbo_" + label.substr(4));
  }
  const std::vector<Objective> three = {Objective::p_targ, Objective::p_coll, Objective::e_energy};
  const ParetoFront a = compute_pareto_front(mdp, three), b = compute_pareto_front(back, three);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t v = 0; v < a.vertices.size(); ++v)
    for (Objective o : three)
      EXPECT_NEAR(a.vertices[v].values.get(o), b.vertices[v].values.get(o), 1e-9 * std::max(1.0, a.vertices[v].values.get(o)));
}

TEST(ExplicitReader, AcceptsAGoodSmallModel) {
  EXPECT_EQ(error_of("# Transitions (MDP)\n3 3 4\n0 0 1 0.5 on\n0 0 2 0.5 on\n1 0 1 1 stay\n2 0 2 1 stay\n"),
            "(no error)");
}

// A chain of `decisions` states, each with "off" to the next and "on" to coll; then targ, coll.
struct ChainModel {
  std::string tra, lab;
};
ChainModel chain_model(std::size_t decisions) {
  const std::size_t targ = decisions, coll = decisions + 1;
  std::string tra = "# Transitions (MDP)\n" + std::to_string(decisions + 2) + " " + std::to_string(2 * decisions + 2) +
                    " " + std::to_string(2 * decisions + 2) + "\n";
  for (std::size_t i = 0; i < decisions; ++i) {
    tra += std::to_string(i) + " 0 " + std::to_string(i + 1) + " 1 off\n";
    tra += std::to_string(i) + " 1 " + std::to_string(coll) + " 1 on\n";
  }
  tra += std::to_string(targ) + " 0 " + std::to_string(targ) + " 1 stay\n";
  tra += std::to_string(coll) + " 0 " + std::to_string(coll) + " 1 stay\n";
  const std::string lab = "0=\"init\" 1=\"coll\" 2=\"targ\"\n0: 0\n" + std::to_string(coll) + ": 1\n" +
                          std::to_string(targ) + ": 2\n";
  return {tra, lab};
}

// The reader keeps about 2 * 200 bytes per choice: 20000 decision states (40002 choices, a
// 0.7 MB file) need about 16 MiB, so a 4 MiB cap stops it partway, at the row where the count
// passes the cap, and 64 MiB does not.
TEST(ExplicitReader, AModelAboveTheMemoryCapIsRefusedAtTheRowThatPassesIt) {
  const ChainModel m = chain_model(20000);
  auto read = [&](std::size_t cap_bytes) {
    std::istringstream t(m.tra), l(m.lab);
    ExplicitSources src{&t, "big.tra", &l, "big.lab", {}, cap_bytes};
    return read_explicit_model(src);
  };
  try {
    read(std::size_t{4} << 20);
    ADD_FAILURE() << "read above the cap";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("big.tra:"));
    EXPECT_THAT(what, HasSubstr("memory cap of 4 MiB (--max-memory)"));
    const int line = std::stoi(what.substr(what.find("big.tra:") + 8));
    EXPECT_GT(line, 1000) << what;   // not refused from the header
    EXPECT_LT(line, 30000) << what;  // stopped well before the end (line 40004)
  }
  EXPECT_EQ(read(std::size_t{64} << 20).state_count(), 20002u);
  EXPECT_EQ(read(0).state_count(), 20002u);  // 0: no cap
}

TEST(ExplicitReader, RejectsRowsNotSummingToOneWithTheirLine) {
  const std::string e = error_of("# Transitions (MDP)\n3 3 4\n0 0 1 0.5 on\n0 0 2 0.4 on\n1 0 1 1 stay\n2 0 2 1 stay\n");
  EXPECT_THAT(e, HasSubstr("bad.tra:3:"));
  EXPECT_THAT(e, HasSubstr("state 0, choice 0 (lines 3-4) sum to 0.9"));
}

TEST(ExplicitReader, RejectsALastChoiceNotSummingToOne) {
  const std::string e = error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 0.75 stay\n");
  EXPECT_THAT(e, HasSubstr("bad.tra:5:"));
  EXPECT_THAT(e, HasSubstr("sum to 0.75"));
}

TEST(ExplicitReader, RejectsUnknownStatesWithTheirLine) {
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 5 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n"),
              HasSubstr("bad.tra:3: transition to unknown state 5 (the header declares 3 states, 0..2)"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n3 0 2 1 stay\n"),
              HasSubstr("bad.tra:5: unknown state 3"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n",
                       "0=\"init\" 1=\"coll\"\n0: 0\n9: 1\n"),
              HasSubstr("bad.lab:3: unknown state 9"));
}

TEST(ExplicitReader, RejectsCyclesWithTheLineClosingThem) {
  const std::string e =
      error_of("# Transitions (MDP)\n3 3 4\n0 0 1 1 off\n1 0 0 0.5 off\n1 0 2 0.5 off\n2 0 2 1 stay\n");
  EXPECT_THAT(e, HasSubstr("bad.tra:4:"));
  EXPECT_THAT(e, HasSubstr("closes the cycle 0 -> 1 -> 0"));
  // A self-loop inside a distribution is a cycle too; only probability-1 self-loops are absorbing.
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 4\n0 0 0 0.5 off\n0 0 1 0.5 off\n1 0 1 1 stay\n2 0 2 1 stay\n"),
              HasSubstr("bad.tra:3: this transition closes the cycle 0 -> 0"));
}

TEST(ExplicitReader, RejectsMalformedFilesClearly) {
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n0 1 2 1 off\n2 0 2 1 stay\n"),
              HasSubstr("bad.tra:5: rows must be sorted"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n2 0 2 1 stay\n1 0 1 1 stay\n"),
              HasSubstr("bad.tra:4: state 1 has no transition (a deadlock): the rows go from state 0 to state 2"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 5\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n"),
              HasSubstr("bad.tra:2: the header declares 5 transitions, the file has 3"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 x on\n1 0 1 1 stay\n2 0 2 1 stay\n"),
              HasSubstr("bad.tra:3: expected the probability (a number), found \"x\""));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 2 2\n0 0 1 1 on\n1 0 1 1 stay\n"),
              HasSubstr("state 2 has no transition"));
  EXPECT_THAT(error_of("3 3\n"), HasSubstr("bad.tra:1: expected the header"));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n",
                       "0=\"init\" 1=\"coll\"\n1: 1\n"),
              HasSubstr("no state carries the label \"init\""));
  EXPECT_THAT(error_of("# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n",
                       "0=\"init\" 1=\"coll\"\n0: 0\n1: 1\n2: 1\n"),
              HasSubstr("bad.lab:4: label \"coll\" marks a second state (2, first on line 3)"));
}

TEST(ExplicitReader, RejectsRewardsOnTransitionsThatDoNotExist) {
  const std::string tra = "# Transitions (MDP)\n3 3 3\n0 0 1 1 on\n1 0 1 1 stay\n2 0 2 1 stay\n";
  EXPECT_THAT(error_of(tra, kLab, "# Reward structure \"energy\"\n# Transition rewards\n3 3 1\n0 0 2 5\n"),
              HasSubstr("bad-energy.trew:4: state 0 choice 0 has no transition to state 2"));
  EXPECT_THAT(error_of(tra, kLab, "# Reward structure \"energy\"\n3 2 0\n"),
              HasSubstr("bad-energy.trew:2: declares 3 states and 2 choices"));
}

TEST(ExplicitReader, AveragesTransitionRewardsThatDifferWithinAChoice) {
  std::istringstream t("# Transitions (MDP)\n3 3 4\n0 0 1 0.25 on\n0 0 2 0.75 on\n1 0 1 1 stay\n2 0 2 1 stay\n");
  std::istringstream l(kLab);
  std::istringstream r("# Reward structure \"duration\"\n# Transition rewards\n3 3 2\n0 0 1 4\n0 0 2 8\n");
  ExplicitSources src{&t, "a.tra", &l, "a.lab", {{&r, "a1.trew"}}};
  const TriangularMdp mdp = read_explicit_model(src);
  EXPECT_DOUBLE_EQ(mdp.state(0).choices[0].duration_s, 0.25 * 4 + 0.75 * 8);
  EXPECT_EQ(mdp.state(0).choices[0].energy_j, 0.0);
}

TEST(ExplicitReader, MissingFilesAreReportedByName) {
  EXPECT_THAT([] { read_explicit_model("/nonexistent-dir/model"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("/nonexistent-dir/model.tra: cannot open")));
}

}  // namespace
}  // namespace tradeoff::exporters
