// import_adversary / check_adversary_against_mdp on the real PRISM LP run of the exported tiny
// scenario (test/data/prism/prism-4.10.2-dev/tiny-scenario/, FREE unreachable there, so PRISM's
// index 23 is SINK) and on hand-edited copies of it: every mismatch with the MDP is refused with
// the adversary file and line, and the states file is what makes the real one map right.
#include "driver/adversary_import.h"

#include <filesystem>
#include <fstream>
#include <regex>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "abstraction/mdp_json.h"
#include "common/input_error.h"
#include "driver/crosscheck.h"
#include "solver/off_path.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class AdversaryImport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tradeoff-adversary-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The real adversary with `from` replaced by `to` (a whole line, or the header).
  std::string edited(const std::string& from, const std::string& to) {
    std::string text = test::slurp(adv_path_);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = (dir_ / "edited.tra").string();
    std::ofstream(path) << text;
    return path;
  }
  // The InputError of importing `path` (with the real states file).
  InputError refusal(const std::string& path, const std::string& states) {
    try {
      import_adversary(mdp_, path, states);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << path << " was accepted";
    return InputError("", 0, "", "");
  }

  fs::path dir_;
  TriangularMdp mdp_ = read_mdp_json(test::prism_fixture("tiny-scenario/mdp.json"));
  std::string adv_path_ = test::prism_fixture("tiny-scenario/lp_min_energy_adversary.tra");
  std::string sta_path_ = test::prism_fixture("tiny-scenario/lp_min_energy_states.sta");
};

TEST_F(AdversaryImport, RealAdversaryWithItsStatesFileGivesPrismsValue) {
  const ImportedAdversary a = import_adversary(mdp_, adv_path_, sta_path_);
  const ObjectiveValues v = evaluate_policy(mdp_, a.strategy.policy);
  EXPECT_TRUE(kAdversaryTolerance.accepts(v.energy_j, 1068.779809999956)) << v.energy_j;
  EXPECT_NEAR(a.strategy.policy.probability(mdp_.decision_state(0, 0), 0), 0.56, 1e-12);  // on
  EXPECT_EQ(a.strategy.states_with_lines, 13u);
  // The driver's own mapping, with the off-path rule applied, is the same policy.
  const PrismStrategy direct =
      policy_from_adversary(mdp_, read_adversary(adv_path_), adv_path_, read_states(sta_path_), sta_path_);
  const Policy canonical = with_canonical_off_path(mdp_, direct.policy);
  for (StateId s = 0; s < mdp_.state_count(); ++s)
    for (std::size_t k = 0; k < mdp_.state(s).choices.size(); ++k)
      EXPECT_EQ(a.strategy.policy.probability(s, k), canonical.probability(s, k)) << s;
}

// PRISM dropped FREE, so its 24 indices look like our 24 state ids, shifted after FREE: the
// transitions of COLL and TARG into SINK (23) give it away.
TEST_F(AdversaryImport, ShiftedIndicesWithoutTheStatesFileAreRefusedAtTheLine) {
  const InputError e = refusal(adv_path_, "");
  EXPECT_EQ(e.file(), adv_path_);
  EXPECT_EQ(e.line(), 16);  // "21 23 1 stay"
  EXPECT_THAT(e.what(), HasSubstr("state 21 (COLL) under 'stay' has no transition to PRISM state 23"));
  EXPECT_THAT(e.what(), HasSubstr("--adversary-states"));
}

TEST_F(AdversaryImport, IndicesAsStateIdsWorkWhenPrismReachedEveryState) {
  // The same strategy written as a run where every state is reached would be: FREE kept (23),
  // SINK = 24, so the header says 25 states and COLL/TARG go to 24.
  std::string text = test::slurp(adv_path_);
  text = std::regex_replace(text, std::regex("^24 \\?"), "25 ?");
  text = std::regex_replace(text, std::regex(" 23 1 stay"), " 24 1 stay");
  const std::string path = (dir_ / "ids.tra").string();
  std::ofstream(path) << text;
  const ImportedAdversary a = import_adversary(mdp_, path);
  EXPECT_THAT(a.mapping, HasSubstr("state ids"));
  const ObjectiveValues v = evaluate_policy(mdp_, a.strategy.policy);
  EXPECT_TRUE(kAdversaryTolerance.accepts(v.energy_j, 1068.779809999956)) << v.energy_j;
}

TEST_F(AdversaryImport, AnotherModelIsRefusedByItsStateCount) {
  const std::string other = test::prism_fixture("adv_p5_lp.tra");  // the 7-state tiny.nm
  const InputError e = refusal(other, "");
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.what(), HasSubstr("7 states, but the MDP has 24 (25 in model.prism, with SINK)"));
}

TEST_F(AdversaryImport, AFileThatIsNoAdversaryIsRefusedAtItsFirstLine) {
  const InputError e = refusal(test::prism_fixture("tiny-scenario/mdp.json"), "");
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.what(), HasSubstr("-exportadv"));
  const InputError vi = refusal(test::prism_fixture("adv_p5_vi.tra"), "");  // no action column
  EXPECT_THAT(vi.what(), HasSubstr("7 states"));
}

TEST_F(AdversaryImport, ActionNotOfferedIsRefusedAtItsLine) {
  const InputError e = refusal(edited("3 6 1 off", "3 6 1 on"), sta_path_);  // s_2^0 offers no `on`
  EXPECT_EQ(e.line(), 8);
  EXPECT_THAT(e.what(), HasSubstr("does not offer action 'on'"));
}

TEST_F(AdversaryImport, WeightsThatDoNotSumToOneAreRefused) {
  const InputError e = refusal(edited("0 1 0.44 off", "0 1 0.34 off"), sta_path_);
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), HasSubstr("sum to 0.9"));
}

// A state of one action whose lines are its transitions scaled (PRISM's LP export wrote an
// unnormalized occupation measure so) is that action: s_1^0 under off, 0.9915 and 0.0085, x 4000.
TEST_F(AdversaryImport, OneActionsScaledLinesAreThatAction) {
  const std::string path = edited("1 3 0.9915 off\n1 21 0.0085 off", "1 3 3966 off\n1 21 34 off");
  const ImportedAdversary a = import_adversary(mdp_, path, sta_path_);
  const StateId s = mdp_.decision_state(1, 0);
  for (std::size_t k = 0; k < mdp_.state(s).choices.size(); ++k)
    EXPECT_EQ(a.strategy.policy.probability(s, k), mdp_.state(s).choices[k].action == Action::off ? 1.0 : 0.0);
}

TEST_F(AdversaryImport, ATransitionOfTheWrongProbabilityIsRefused) {
  // s_1^0 under off: 0.9915 to s_2^0 and 0.0085 to coll; moving weight between them keeps the sum.
  const std::string path = edited("1 3 0.9915 off\n1 21 0.0085 off", "1 3 0.9815 off\n1 21 0.0185 off");
  const InputError e = refusal(path, sta_path_);
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("with probability 0.9915 in the MDP"));
}

TEST_F(AdversaryImport, TruncatedDigitsAreAccepted) {
  // 6 significant digits of a randomized choice: within the rounding the file has anyway.
  const ImportedAdversary a = import_adversary(mdp_, edited("0 1 0.44 off\n0 2 0.56 on", "0 1 0.440001 off\n0 2 0.559999 on"),
                                               sta_path_);
  EXPECT_NEAR(a.strategy.policy.probability(mdp_.decision_state(0, 0), 0), 0.559999, 1e-12);
}

}  // namespace
}  // namespace tradeoff
