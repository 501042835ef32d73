#include "exporters/explicit_writer.h"

#include <gtest/gtest.h>

#include <sstream>

#include "exporters/explicit_reader.h"
#include "golden_files.h"
#include "reference_values.h"
#include "sample_mdp.h"

namespace tradeoff::exporters {
namespace {

template <typename Fn>
std::string text_of(Fn fn) {
  std::ostringstream out;
  fn(out);
  return out.str();
}

TEST(ExplicitWriter, MatchesGoldenFiles) {
  const TriangularMdp mdp = test::small_mdp();
  test::expect_golden("small", "model.tra", text_of([&](std::ostream& o) { write_explicit_tra(mdp, o); }));
  test::expect_golden("small", "model.sta", text_of([&](std::ostream& o) { write_explicit_sta(mdp, o); }));
  test::expect_golden("small", "model.lab", text_of([&](std::ostream& o) { write_explicit_lab(mdp, o); }));
  for (RewardKind r : kAllRewards)
    test::expect_golden("small", std::string("model-") + reward_name(r) + ".trew",
                        text_of([&](std::ostream& o) { write_explicit_trew(mdp, r, o); }));
}

TEST(ExplicitWriter, HeaderCountsStatesChoicesAndTransitions) {
  const TriangularMdp mdp = test::small_mdp();
  std::istringstream tra(text_of([&](std::ostream& o) { write_explicit_tra(mdp, o); }));
  std::string comment;
  std::getline(tra, comment);
  EXPECT_EQ(comment, "# Transitions (MDP)");
  std::size_t states = 0, choices = 0, transitions = 0;
  tra >> states >> choices >> transitions;
  EXPECT_EQ(states, mdp.state_count());  // no SINK: the MDP exactly
  EXPECT_EQ(choices, mdp.choice_count());
  std::size_t expected = 0;
  for (const auto& st : mdp.states())
    for (const auto& c : st.choices) expected += c.transitions.size();
  EXPECT_EQ(transitions, expected);
}

TEST(ExplicitWriter, RewardFileNamesItsStructureOnTheFirstLine) {
  const TriangularMdp mdp = test::small_mdp();
  std::istringstream trew(text_of([&](std::ostream& o) { write_explicit_trew(mdp, RewardKind::energy_loc, o); }));
  std::string first;
  std::getline(trew, first);
  EXPECT_EQ(first, "# Reward structure \"energy_loc\"");
}

void expect_same_mdp(const TriangularMdp& a, const TriangularMdp& b) {
  ASSERT_EQ(a.state_count(), b.state_count());
  EXPECT_EQ(a.initial(), b.initial());
  EXPECT_EQ(a.coll(), b.coll());
  EXPECT_EQ(a.targ(), b.targ());
  EXPECT_EQ(a.free(), b.free());
  for (StateId s = 0; s < a.state_count(); ++s) {
    const MdpState& x = a.state(s);
    const MdpState& y = b.state(s);
    EXPECT_EQ(x.kind, y.kind) << "state " << s;
    ASSERT_EQ(x.choices.size(), y.choices.size()) << "state " << s;
    for (std::size_t c = 0; c < x.choices.size(); ++c) {
      const Choice& p = x.choices[c];
      const Choice& q = y.choices[c];
      EXPECT_EQ(p.action, q.action);
      EXPECT_EQ(p.energy_j, q.energy_j);  // bit-identical
      EXPECT_EQ(p.energy_loc_j, q.energy_loc_j);
      EXPECT_EQ(p.duration_s, q.duration_s);
      ASSERT_EQ(p.transitions.size(), q.transitions.size());
      for (std::size_t t = 0; t < p.transitions.size(); ++t) {
        EXPECT_EQ(p.transitions[t].target, q.transitions[t].target);
        EXPECT_EQ(p.transitions[t].probability, q.transitions[t].probability);
      }
    }
  }
}

TEST(ExplicitWriter, FilesReadBackGiveTheSameMdp) {
  const TriangularMdp mdp = test::small_mdp();
  const std::string dir = test::temp_dir("roundtrip");
  const auto paths = write_explicit_files(mdp, dir + "/model");
  EXPECT_EQ(paths.size(), 6u);
  ExplicitReadInfo info;
  const TriangularMdp back = read_explicit_model(dir + "/model.tra", &info);
  EXPECT_FALSE(back.is_triangular());
  expect_same_mdp(mdp, back);
  EXPECT_EQ(info.rewards_read, (std::vector<std::string>{"duration", "energy", "energy_loc"}));
  EXPECT_TRUE(info.rewards_ignored.empty());
  // The same optimal values from both (the front's extreme points).
  for (auto opt : {test::Optimum::min, test::Optimum::max}) {
    EXPECT_EQ(test::optimal_value(mdp, mdp.targ(), opt), test::optimal_value(back, back.targ(), opt));
    EXPECT_EQ(test::optimal_value(mdp, mdp.coll(), opt), test::optimal_value(back, back.coll(), opt));
    EXPECT_EQ(test::optimal_value(mdp, mdp.state_count(), opt, test::energy_of),
              test::optimal_value(back, back.state_count(), opt, test::energy_of));
  }
  // The prefix and the directory name the same files.
  expect_same_mdp(mdp, read_explicit_model(dir + "/model"));
  expect_same_mdp(mdp, read_explicit_model(dir));
}

}  // namespace
}  // namespace tradeoff::exporters
