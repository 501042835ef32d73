// Schedules: the point a schedule is built for evaluates back to it (mixtures of vertices),
// schedule.csv round trips and rejects bad files, sigma_on / sigma_off follow their definition.
#include "solver/schedule.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/input_error.h"
#include "solver/front_membership.h"
#include "solver/mixture.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "solver/reference_schedules.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

const std::vector<Objective> kThree = {Objective::p_targ, Objective::p_coll, Objective::e_energy};

TEST(Schedule, MixtureOfVerticesEvaluatesToTheCombination) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomTriangularOptions o;
    o.waypoints = 15;
    o.seed = seed;
    const TriangularMdp mdp = random_triangular_mdp(o);
    const ParetoFront f = compute_pareto_front(mdp, kThree);
    ASSERT_GE(f.vertices.size(), 2u);
    std::vector<std::vector<std::uint8_t>> choices;
    std::vector<double> w;
    for (std::size_t v = 0; v < f.vertices.size() && v < 3; ++v) choices.push_back(f.vertices[v].choice);
    w = choices.size() == 3 ? std::vector<double>{0.2, 0.5, 0.3} : std::vector<double>{0.35, 0.65};
    const Policy p = mixture_policy(mdp, choices, w);
    ObjectiveValues expected;
    for (std::size_t k = 0; k < w.size(); ++k)
      for (Objective ob : all_objectives())
        expected.set(ob, expected.get(ob) + w[k] * f.vertices[k].values.get(ob));
    const ObjectiveValues got = evaluate_policy(mdp, p);
    for (Objective ob : all_objectives())
      EXPECT_NEAR(got.get(ob), expected.get(ob), 1e-9 * std::max(1.0, std::abs(expected.get(ob))))
          << objective_name(ob);
    // The same through the (i, j)-keyed Schedule and its CSV file.
    const Schedule s = schedule_from_policy(mdp, p);
    std::stringstream csv;
    write_schedule_csv(s, csv);
    const Schedule back = read_schedule_csv(csv, "memory");
    const ObjectiveValues again = evaluate_schedule(mdp, back);
    EXPECT_NEAR(again.energy_j, expected.energy_j, 1e-9 * expected.energy_j);
    EXPECT_NEAR(again.p_targ, expected.p_targ, 1e-9);
    EXPECT_TRUE(is_weakly_dominated_by_front(f, got));
  }
}

TEST(Schedule, CsvRoundTripIsExact) {
  Schedule s(2);
  s.set_probability(0, 0, Action::on, 1.0 / 3.0);
  s.set_probability(0, 0, Action::off, 2.0 / 3.0);
  s.set_probability(1, 0, Action::sbo, 1.0);
  s.set_probability(1, 1, Action::on, 1.0);
  for (int j = 0; j <= 2; ++j) s.set_probability(2, j, Action::end, 1.0);
  std::stringstream csv;
  write_schedule_csv(s, csv);
  EXPECT_EQ(csv.str().substr(0, 19), "i,j,on,off,sbo,end\n");
  const Schedule back = read_schedule_csv(csv, "memory");
  ASSERT_EQ(back.waypoints(), 2);
  EXPECT_EQ(back.probability(0, 0, Action::on), 1.0 / 3.0);
  EXPECT_EQ(back.probability(0, 0, Action::off), 2.0 / 3.0);
  EXPECT_EQ(back.likeliest(1, 0), Action::sbo);
  EXPECT_FALSE(back.is_deterministic(0, 0));
  EXPECT_TRUE(back.is_deterministic(1, 1));
}

TEST(Schedule, CsvReaderRejectsBadFiles) {
  auto read = [](const std::string& text) {
    std::stringstream in(text);
    return read_schedule_csv(in, "bad.csv");
  };
  const std::string head = "i,j,on,off,sbo,end\n";
  const std::string good_rest = "1,0,0,0,0,1\n1,1,0,0,0,1\n";
  EXPECT_NO_THROW(read(head + "0,0,1,0,0,0\n" + good_rest));
  EXPECT_THROW(read("i,j,on,off\n"), InputError);
  EXPECT_THROW(read(head + "0,0,0.5,0,0,0\n" + good_rest), InputError);   // sums to 0.5
  EXPECT_THROW(read(head + "0,0,1,0,0\n" + good_rest), InputError);       // 5 cells
  EXPECT_THROW(read(head + "0,0,x,0,0,0\n" + good_rest), InputError);     // not a number
  EXPECT_THROW(read(head + "0,1,1,0,0,0\n" + good_rest), InputError);     // j > i
  EXPECT_THROW(read(head + good_rest), InputError);                       // (0,0) missing
  EXPECT_THROW(read(head + "0,0,1,0,0,0\n0,0,1,0,0,0\n" + good_rest), InputError);  // twice
  try {
    read(head + "0,0,0.5,0,0,0\n" + good_rest);
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "bad.csv");
  }
}

// A file of more rows than the largest scenario's triangle is refused at the first row beyond,
// before the reader keeps more; one row fewer is read through (and then refused for its
// duplicates, a later check).
TEST(Schedule, CsvReaderStopsAtTheRowLimit) {
  const std::string row = "0,0,1,0,0,0\n";
  auto text_of = [&](std::size_t rows) {
    std::string text = "i,j,on,off,sbo,end\n";
    text.reserve(text.size() + rows * row.size());
    for (std::size_t k = 0; k < rows; ++k) text += row;
    return text;
  };
  auto error_of = [](const std::string& text) {
    std::stringstream in(text);
    try {
      read_schedule_csv(in, "huge.csv");
    } catch (const InputError& e) {
      return std::make_pair(e.line(), std::string(e.what()));
    }
    return std::make_pair(0, std::string("(read)"));
  };
  const auto [line, what] = error_of(text_of(kMaxScheduleRows + 1));
  EXPECT_EQ(line, static_cast<int>(kMaxScheduleRows) + 2) << what;  // the header is line 1
  EXPECT_NE(what.find("more than 2003001 rows"), std::string::npos) << what;
  const auto [line_below, what_below] = error_of(text_of(kMaxScheduleRows));
  EXPECT_EQ(what_below.find("more than"), std::string::npos) << what_below;
  EXPECT_NE(what_below.find("n >= 1"), std::string::npos) << what_below;  // all rows at i = 0
}

TEST(Schedule, RejectsActionsTheMdpDoesNotOffer) {
  RandomTriangularOptions o;
  o.waypoints = 3;
  const TriangularMdp mdp = random_triangular_mdp(o);
  Schedule s = schedule_from_policy(mdp, Policy::deterministic(mdp, sigma_off_choices(mdp)));
  s.set_probability(1, 0, Action::off, 0.0);
  s.set_probability(1, 0, Action::on, 1.0);  // `on` is never offered at s_i^j, j < i
  EXPECT_THROW(evaluate_schedule(mdp, s), InputError);
}

TEST(ReferenceSchedules, FollowTheirDefinition) {
  RandomTriangularOptions o;
  o.waypoints = 8;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const auto on = sigma_on_choices(mdp);
  const auto off = sigma_off_choices(mdp);
  for (StateId id = 0; id < mdp.state_count(); ++id) {
    const MdpState& s = mdp.state(id);
    if (s.kind != StateKind::decision) continue;
    const Action a_on = s.choices[on[id]].action, a_off = s.choices[off[id]].action;
    if (s.i == mdp.waypoints()) {
      EXPECT_EQ(a_on, Action::end);
      EXPECT_EQ(a_off, Action::end);
    } else {
      EXPECT_EQ(a_off, Action::off);
      if (s.i == s.j) {
        EXPECT_EQ(a_on, Action::on);
      }
    }
  }
  // sigma_on stays localized: it never reaches an s_i^j with j < i.
  const ObjectiveValues v_on = test::evaluate_choices(mdp, on);
  const ObjectiveValues v_off = test::evaluate_choices(mdp, off);
  EXPECT_GT(v_on.energy_loc_j, 0.0);
  EXPECT_EQ(v_off.energy_loc_j, 0.0);
  // sigma_off minimizes energy on these MDPs (off is the cheapest law everywhere), so it is a vertex.
  const ParetoFront f = compute_pareto_front(mdp, kThree);
  EXPECT_GE(vertex_index(f, v_off), 0);
}

}  // namespace
}  // namespace tradeoff
