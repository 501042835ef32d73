// The off-path rule of schedule.csv (solver/off_path.h) on a hand-built 2-waypoint MDP whose
// reachable states are worked out by hand: reached rows are kept exactly (randomized ones too),
// every other decision row takes its first choice, the values do not move, and two policies
// with the same choices where they are used write byte-identical schedule.csv files.
#include "solver/off_path.h"

#include <gtest/gtest.h>

#include <sstream>

#include "solver/schedule.h"

namespace tradeoff {
namespace {

// s_0^0: on -> s_1^1; off -> s_1^0 (8 of 10) or coll.  s_1^1: on -> s_2^2; off -> s_2^1.
// s_1^0: sbo -> s_2^2; off -> s_2^0.  s_2^j: end -> targ (9 of 10) or free.
TriangularMdp hand_mdp() {
  TriangularMdp mdp(2, 10);
  auto add = [&](int i, int j, Action a, std::vector<Transition> t, double energy) {
    Choice c{a, std::move(t)};
    c.energy_j = energy;
    mdp.state(mdp.decision_state(i, j)).choices.push_back(std::move(c));
  };
  add(0, 0, Action::on, {{mdp.decision_state(1, 1), 10, 1.0}}, 5.0);
  add(0, 0, Action::off, {{mdp.decision_state(1, 0), 8, 0.8}, {mdp.coll(), 2, 0.2}}, 1.0);
  add(1, 1, Action::on, {{mdp.decision_state(2, 2), 10, 1.0}}, 5.0);
  add(1, 1, Action::off, {{mdp.decision_state(2, 1), 10, 1.0}}, 1.0);
  add(1, 0, Action::sbo, {{mdp.decision_state(2, 2), 10, 1.0}}, 3.0);
  add(1, 0, Action::off, {{mdp.decision_state(2, 0), 10, 1.0}}, 1.0);
  for (int j = 0; j <= 2; ++j) add(2, j, Action::end, {{mdp.targ(), 9, 0.9}, {mdp.free(), 1, 0.1}}, 0.0);
  return mdp;
}

std::string csv_of(const TriangularMdp& mdp, const Policy& p) {
  std::ostringstream out;
  write_schedule_csv(schedule_from_policy(mdp, p), out);
  return out.str();
}

// k: the choice index at each decision state, in the order s_0^0, s_1^0, s_1^1, s_2^0, ...
Policy deterministic(const TriangularMdp& mdp, std::vector<std::uint8_t> decision_choices) {
  std::vector<std::uint8_t> choice(mdp.state_count(), 0);
  for (std::size_t s = 0; s < decision_choices.size(); ++s) choice[s] = decision_choices[s];
  return Policy::deterministic(mdp, choice);
}

TEST(OffPath, ReachedStatesFollowTheChosenActionsOnly) {
  const TriangularMdp mdp = hand_mdp();
  // `on` at s_0^0, `off` at s_1^1: s_0^0, s_1^1, s_2^1, then targ and free.
  const auto reached = states_reached(mdp, deterministic(mdp, {0, 0, 1, 0, 0, 0}));
  std::vector<bool> expected(mdp.state_count(), false);
  for (StateId s : {mdp.decision_state(0, 0), mdp.decision_state(1, 1), mdp.decision_state(2, 1), mdp.targ(),
                    mdp.free()})
    expected[s] = true;
  EXPECT_EQ(reached, expected);
}

TEST(OffPath, UnreachedRowsTakeTheFirstChoiceAndReachedRowsStay) {
  const TriangularMdp mdp = hand_mdp();
  // Randomized at s_0^0 (on 0.3, off 0.7), `off` at s_1^0 (its second choice), `off` at s_1^1.
  Policy p = deterministic(mdp, {0, 1, 1, 0, 0, 0});
  p.set(mdp.decision_state(0, 0), 0, 0.3);
  p.set(mdp.decision_state(0, 0), 1, 0.7);
  const Policy c = with_canonical_off_path(mdp, p);
  for (StateId s = 0; s < mdp.state_count(); ++s)
    for (std::size_t k = 0; k < mdp.state(s).choices.size(); ++k)
      EXPECT_EQ(c.probability(s, k), p.probability(s, k)) << s << " " << k;  // reached, or one choice (s_2^2)
  // `on` at s_0^0 leaves s_1^0 and s_2^0 unreached: s_1^0 takes sbo (its first choice), s_1^1's
  // off stays (reached), s_2^2 is unreached but has one choice anyway.
  const Policy on = deterministic(mdp, {0, 1, 1, 0, 0, 0});
  const Policy canonical = with_canonical_off_path(mdp, on);
  EXPECT_EQ(canonical.probability(mdp.decision_state(1, 0), 0), 1.0);
  EXPECT_EQ(canonical.probability(mdp.decision_state(1, 0), 1), 0.0);
  EXPECT_EQ(canonical.probability(mdp.decision_state(1, 1), 1), 1.0);
  const ObjectiveValues before = evaluate_policy(mdp, on), after = evaluate_policy(mdp, canonical);
  for (Objective o : all_objectives()) EXPECT_EQ(before.get(o), after.get(o)) << objective_name(o);
  EXPECT_DOUBLE_EQ(after.energy_j, 6.0);  // on, then off: 5 + 1
  EXPECT_DOUBLE_EQ(after.p_targ, 0.9);
}

TEST(OffPath, SameChoicesWhereUsedWriteIdenticalFiles) {
  const TriangularMdp mdp = hand_mdp();
  // Both take `on` at s_0^0 and `on` at s_1^1; they differ at s_1^0 and s_2^x only, never reached.
  const Policy a = deterministic(mdp, {0, 0, 0, 0, 0, 0});
  const Policy b = deterministic(mdp, {0, 1, 0, 0, 0, 0});
  ASSERT_NE(csv_of(mdp, a), csv_of(mdp, b));  // as computed, the files differ
  EXPECT_EQ(csv_of(mdp, with_canonical_off_path(mdp, a)), csv_of(mdp, with_canonical_off_path(mdp, b)));
  // A different on-path choice still shows.
  const Policy c = deterministic(mdp, {0, 0, 1, 0, 0, 0});
  EXPECT_NE(csv_of(mdp, with_canonical_off_path(mdp, a)), csv_of(mdp, with_canonical_off_path(mdp, c)));
}

}  // namespace
}  // namespace tradeoff
