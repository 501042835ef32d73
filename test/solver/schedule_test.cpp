// Schedules: the point a schedule is built for evaluates back to it (mixtures of vertices),
// schedule.csv round trips and rejects bad files, sigma_on / sigma_off follow their definition;
// the same with two localization modules (rows (i, j, m), columns on:NAME / sbo:NAME).
#include "solver/schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "common/input_error.h"
#include "solver/front_membership.h"
#include "solver/mixture.h"
#include "solver/off_path.h"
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

// ---- Several localization modules ----

TEST(ModularSchedule, ColumnsRowsAndOneModuleFormsAgree) {
  Schedule s(2, {"gnss", "lidar"});
  EXPECT_EQ(s.modules(), 2);
  EXPECT_EQ(s.columns(), 6);
  // Rows: (0,0); (1,0), (1,1,g), (1,1,l); (2,0), (2,1,g), (2,1,l), (2,2,g), (2,2,l).
  EXPECT_EQ(s.row_count(), 9u);
  const std::vector<std::string> labels = {"on:gnss", "on:lidar", "off", "sbo:gnss", "sbo:lidar", "end"};
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(s.column_label(c), labels[static_cast<std::size_t>(c)]);
    const ScheduleChoice sc = s.column_choice(c);
    EXPECT_EQ(s.column(sc.action, sc.module), c);
  }
  EXPECT_EQ(s.column(Action::on, 2), -1);
  EXPECT_EQ(s.column(Action::stay, 0), -1);
  s.set_probability(1, 1, 1, Action::sbo, 0, 0.25);
  s.set_probability(1, 1, 1, Action::on, 1, 0.75);
  EXPECT_EQ(s.probability(1, 1, 1, Action::on, 1), 0.75);
  EXPECT_EQ(s.probability(1, 1, 0, Action::on, 1), 0.0);  // another row
  EXPECT_EQ(s.row(1, 1, 1)[1], 0.75);
  EXPECT_EQ(s.row(1, 1, 1)[3], 0.25);
  EXPECT_EQ(s.likeliest(1, 1, 1), (ScheduleChoice{Action::on, 1}));
  EXPECT_FALSE(s.is_deterministic(1, 1, 1));
  EXPECT_EQ(s.state_label(2, 1, 1), "s_2^1,lidar");
  EXPECT_EQ(s.state_label(2, 0, 0), "s_2^0");
  EXPECT_THROW(s.row(1, 0, 1), std::out_of_range);   // j = 0 has no module
  EXPECT_THROW(s.row(1, 1, 2), std::out_of_range);
  EXPECT_THROW(s.distribution(1, 1), std::logic_error);  // the one-module form refuses two modules
  EXPECT_THROW(Schedule(2, {"gnss"}), std::invalid_argument);
  EXPECT_THROW(Schedule(2, {"gnss", "2x"}), std::invalid_argument);
  // One module: the columns are kActions and the forms without m are the same rows.
  Schedule one(2);
  EXPECT_EQ(one.columns(), 4);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(one.column_choice(c).action, Schedule::kActions[static_cast<std::size_t>(c)]);
  one.set_probability(2, 1, Action::sbo, 1.0);
  EXPECT_EQ(one.probability(2, 1, 0, Action::sbo, 0), 1.0);
  EXPECT_EQ(one.distribution(2, 1)[2], 1.0);
}

// The file of a small two-module schedule, written out by hand.
TEST(ModularSchedule, CsvIsWrittenAsDocumented) {
  Schedule s(1, {"gnss", "lidar"});
  s.set_probability(0, 0, 0, Action::on, 1, 0.5);
  s.set_probability(0, 0, 0, Action::off, 0, 0.5);
  s.set_probability(1, 0, 0, Action::end, 0, 1.0);
  s.set_probability(1, 1, 0, Action::end, 0, 1.0);
  s.set_probability(1, 1, 1, Action::end, 0, 1.0);
  std::stringstream csv;
  write_schedule_csv(s, csv);
  EXPECT_EQ(csv.str(),
            "i,j,m,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar,end\n"
            "0,0,-,0,0.5,0.5,0,0,0\n"
            "1,0,-,0,0,0,0,0,1\n"
            "1,1,gnss,0,0,0,0,0,1\n"
            "1,1,lidar,0,0,0,0,0,1\n");
  const Schedule back = read_schedule_csv(csv, "memory");
  EXPECT_EQ(back.module_names(), (std::vector<std::string>{"gnss", "lidar"}));
  EXPECT_EQ(back.probability(0, 0, 0, Action::on, 1), 0.5);
  EXPECT_EQ(back.line(1, 1, 1), 5);
}

TEST(ModularSchedule, MixtureRoundTripsThroughTheCsvAndEvaluatesToTheCombination) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TriangularMdp mdp = random_triangular_mdp(two_module_options(6, seed));
    const ParetoFront f = compute_pareto_front(mdp, kThree);
    ASSERT_GE(f.vertices.size(), 2u);
    const std::vector<double> w = {0.4, 0.6};
    const Policy p = mixture_policy(mdp, {f.vertices[0].choice, f.vertices[1].choice}, w);
    const ObjectiveValues expected = evaluate_policy(mdp, p);
    const Schedule s = schedule_from_policy(mdp, p);
    EXPECT_EQ(s.module_names(), mdp.module_names());
    std::stringstream csv;
    write_schedule_csv(s, csv);
    std::string header;
    std::getline(std::stringstream(csv.str()), header);
    EXPECT_EQ(header, "i,j,m,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar,end");
    // One row per decision state of the MDP.
    const std::string text = csv.str();
    EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), mdp.state_count() - 3 + 1);
    const Schedule back = read_schedule_csv(csv, "memory");
    const ObjectiveValues got = evaluate_schedule(mdp, back);
    for (Objective ob : all_objectives())
      EXPECT_NEAR(got.get(ob), w[0] * f.vertices[0].values.get(ob) + w[1] * f.vertices[1].values.get(ob),
                  1e-9 * std::max(1.0, std::abs(expected.get(ob))))
          << objective_name(ob);
    // And back to the very policy: every choice keeps its probability.
    const Policy again = policy_from_schedule(mdp, back);
    for (StateId id = 0; id < mdp.state_count(); ++id)
      for (std::size_t k = 0; k < mdp.state(id).choices.size(); ++k)
        if (mdp.state(id).kind == StateKind::decision) {
          EXPECT_EQ(again.probability(id, k), p.probability(id, k));
        }
  }
}

TEST(ModularSchedule, CsvReaderRejectsBadFiles) {
  auto error_of = [](const std::string& text) {
    std::stringstream in(text);
    try {
      read_schedule_csv(in, "bad.csv");
    } catch (const InputError& e) {
      return std::make_pair(e.line(), std::string(e.what()));
    }
    return std::make_pair(-1, std::string("(read)"));
  };
  const std::string head = "i,j,m,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar,end\n";
  const std::string rest = "1,0,-,0,0,0,0,0,1\n1,1,gnss,0,0,0,0,0,1\n1,1,lidar,0,0,0,0,0,1\n";
  EXPECT_EQ(error_of(head + "0,0,-,1,0,0,0,0,0\n" + rest).first, -1);
  // Headers: sbo in another order, one module, a bad name, a module twice, no end.
  for (const char* bad : {"i,j,m,on:gnss,on:lidar,off,sbo:lidar,sbo:gnss,end\n", "i,j,m,on:gnss,off,sbo:gnss,end\n",
                          "i,j,m,on:gnss,on:2d,off,sbo:gnss,sbo:2d,end\n",
                          "i,j,m,on:gnss,on:gnss,off,sbo:gnss,sbo:gnss,end\n", "i,j,m,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar\n",
                          "i,j,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar,end\n"}) {
    const auto [line, what] = error_of(bad + std::string("0,0,-,1,0,0,0,0,0\n") + rest);
    EXPECT_EQ(line, 1) << bad << what;
    EXPECT_NE(what.find("header"), std::string::npos) << what;
  }
  // Rows: the module cell.
  auto expect_line = [&](const std::string& text, int line, const std::string& part) {
    const auto [l, what] = error_of(text);
    EXPECT_EQ(l, line) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  };
  expect_line(head + "0,0,gnss,1,0,0,0,0,0\n" + rest, 2, "expected \"-\" for j = 0");
  expect_line(head + "0,0,-,1,0,0,0,0,0\n1,0,-,0,0,0,0,0,1\n1,1,-,0,0,0,0,0,1\n1,1,lidar,0,0,0,0,0,1\n", 4,
              "gnss, lidar");
  expect_line(head + "0,0,-,1,0,0,0,0,0\n1,0,-,0,0,0,0,0,1\n1,1,uwb,0,0,0,0,0,1\n1,1,lidar,0,0,0,0,0,1\n", 4, "uwb");
  expect_line(head + "0,0,-,1,0,0,0,0,0\n" + rest + "1,1,gnss,0,0,0,0,0,1\n", 6, "listed twice");
  expect_line(head + "0,0,-,1,0,0,0,0\n" + rest, 2, "expected 9 comma-separated values");
  expect_line(head + "0,0,-,0.5,0,0,0,0,0\n" + rest, 2, "sum to");
  // A missing (i, j, m) names its module.
  expect_line(head + "0,0,-,1,0,0,0,0,0\n1,0,-,0,0,0,0,0,1\n1,1,gnss,0,0,0,0,0,1\n", 0, "i=1, j=1, m=lidar");
}

TEST(ModularSchedule, PolicyFromScheduleChecksModulesAndOfferedChoices) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(4, 2));
  const Schedule off = schedule_from_policy(mdp, Policy::deterministic(mdp, sigma_off_choices(mdp)));
  EXPECT_NO_THROW(evaluate_schedule(mdp, off));
  // Another module list: refused, naming both.
  Schedule renamed(4, {"gnss", "uwb"});
  off.for_each_row([&](int i, int j, int m) {
    for (int c = 0; c < off.columns(); ++c) {
      const ScheduleChoice sc = off.column_choice(c);
      renamed.set_probability(i, j, m, sc.action, sc.module, off.row(i, j, m)[static_cast<std::size_t>(c)]);
    }
  });
  try {
    evaluate_schedule(mdp, renamed);
    ADD_FAILURE() << "accepted a schedule of other modules";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnss, uwb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gnss, lidar"), std::string::npos) << e.what();
  }
  // A one-module schedule on the two-module MDP: refused too.
  EXPECT_THROW(evaluate_schedule(mdp, Schedule(4)), InputError);
  // on:lidar at s_1^{1,gnss}: only on:gnss is offered there.
  Schedule s = off;
  s.set_probability(1, 1, 0, Action::off, 0, 0.0);
  s.set_probability(1, 1, 0, Action::on, 1, 1.0);
  try {
    evaluate_schedule(mdp, s);
    ADD_FAILURE() << "accepted on:lidar at s_1^1,gnss";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("on:lidar, which s_1^1,gnss does not offer"), std::string::npos) << what;
    EXPECT_NE(what.find("it offers on:gnss, off"), std::string::npos) << what;
  }
}

// sigma_on:NAME keeps its own module on: on:NAME at s_0^0 and on every s_i^{i,NAME}; it reaches
// no state of the other module and no s_i^j with j < i.
TEST(ReferenceSchedules, EveryModuleHasItsSigmaOn) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(7, 5));
  EXPECT_EQ(sigma_on_name(mdp, 1), "sigma_on:lidar");
  for (int module = 0; module < 2; ++module) {
    const auto on = sigma_on_choices(mdp, module);
    const Policy p = Policy::deterministic(mdp, on);
    const std::vector<bool> reached = states_reached(mdp, p);
    for (StateId id = 0; id < mdp.state_count(); ++id) {
      const MdpState& s = mdp.state(id);
      if (s.kind != StateKind::decision) continue;
      const Choice& c = s.choices[on[id]];
      if (reached[id]) {
        EXPECT_TRUE(s.i == s.j && (s.i == 0 || s.m == module)) << mdp.state_label(id);
        if (s.i < mdp.waypoints()) {
          EXPECT_EQ(mdp.action_label(c), std::string("on:") + (module == 0 ? "gnss" : "lidar")) << mdp.state_label(id);
        }
      }
      if (s.i < mdp.waypoints() && s.i != s.j && c.action == Action::sbo) {
        EXPECT_EQ(c.module, module);
      }
    }
  }
  EXPECT_THROW(sigma_on_choices(mdp, 2), std::invalid_argument);
  // The off-path rule keeps its meaning: the values of a schedule do not move, and the unreached
  // rows take their first choice.
  const Policy p = Policy::deterministic(mdp, sigma_on_choices(mdp, 1));
  const Policy canonical = with_canonical_off_path(mdp, p);
  EXPECT_NEAR(evaluate_policy(mdp, canonical).energy_j, evaluate_policy(mdp, p).energy_j, 1e-9);
  const StateId unreached = mdp.decision_state(3, 2, 0);
  EXPECT_EQ(canonical.probability(unreached, 0), 1.0);
}

}  // namespace
}  // namespace tradeoff
