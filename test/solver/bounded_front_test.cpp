// The bound a bounded window gives (docs/semantics.md "Bounded window"), on every shipped
// scenario: each schedule's P_targ and P_coll on the bounded MDP are within its reported gap of
// the full MDP's, on the conservative side, so the front moves by no more than the gap.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/window_gap.h"
#include "solver/objective.h"
#include "solver/pareto_front.h"
#include "solver/pareto_report.h"
#include "solver/policy.h"
#include "solver/schedule.h"
#include "solver/schedule_view.h"

namespace tradeoff {
namespace {

constexpr double kRounding = 1e-9;

// The same schedule on both MDPs: the bounded one loses at most `gap` of the full one's P_targ,
// adds at most `gap` to its P_coll, and leaves out energy (never adds any).
void expect_within_gap(const ObjectiveValues& bounded, const ObjectiveValues& full, double gap) {
  EXPECT_LE(bounded.p_targ, full.p_targ + kRounding);
  EXPECT_GE(bounded.p_targ + gap + kRounding, full.p_targ);
  EXPECT_GE(bounded.p_coll + kRounding, full.p_coll);
  EXPECT_LE(bounded.p_coll - gap - kRounding, full.p_coll);
  EXPECT_LE(bounded.energy_j, full.energy_j * (1 + 1e-12) + kRounding);
  EXPECT_LE(bounded.duration_s, full.duration_s * (1 + 1e-12) + kRounding);
}

double best(const ParetoFront& f, Objective o) {
  double v = is_maximized(o) ? -1.0 : 2.0;
  for (const ParetoVertex& x : f.vertices) v = is_maximized(o) ? std::max(v, x.values.get(o)) : std::min(v, x.values.get(o));
  return v;
}

// (scenario, window): "auto" at the shipped epsilon, "auto:E", or an offset K.
class BoundedFront : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BoundedFront, MovesByNoMoreThanTheReportedGap) {
  const auto [name, window] = GetParam();
  const Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  BuildOptions o;
  o.particles = 150;
  o.threads = 2;
  o.show_progress = false;
  o.window = AbstractionWindow{};  // the shipped long scenario bounds itself; the reference is full
  const TriangularMdp full = build_mdp(sc, o);
  const std::string spec = window;
  o.window = parse_window(spec.substr(0, spec.find(':')));
  if (spec.find(':') != std::string::npos) o.window_epsilon = std::stod(spec.substr(spec.find(':') + 1));
  const TriangularMdp bounded = build_mdp(sc, o);
  const std::vector<Objective> objectives = scenario_objectives(sc);
  const ParetoReport rb = make_pareto_report(bounded, compute_pareto_front(bounded, objectives));
  const ParetoReport rf = make_pareto_report(full, compute_pareto_front(full, objectives));
  if (spec != "auto") {
    ASSERT_TRUE(is_bounded(bounded)) << "this case needs a window that prunes";
  }
  const double worst = worst_case_pruned_mass(bounded);
  if (is_bounded(bounded)) {
    ASSERT_TRUE(rb.window.has_value());
    EXPECT_EQ(rb.window->worst_gap, worst);
  }
  // Every vertex of the bounded front, run on the full MDP, within its reported gap.
  for (const ParetoVertex& v : rb.front.vertices) {
    EXPECT_LE(v.gap, worst + kRounding);
    expect_within_gap(v.values, evaluate_policy(full, Policy::deterministic(full, v.choice)), v.gap);
  }
  // Every vertex of the full front, run on the bounded MDP, within the gap it has there.
  for (const ParetoVertex& v : rf.front.vertices) {
    const double gap = pruned_mass(bounded, v.choice);
    expect_within_gap(evaluate_policy(bounded, Policy::deterministic(bounded, v.choice)), v.values, gap);
  }
  // So the front's extremes move by at most the worst-case gap, toward caution.
  EXPECT_LE(best(rb.front, Objective::p_targ), best(rf.front, Objective::p_targ) + kRounding);
  EXPECT_GE(best(rb.front, Objective::p_targ) + worst + kRounding, best(rf.front, Objective::p_targ));
  EXPECT_GE(best(rb.front, Objective::p_coll) + kRounding, best(rf.front, Objective::p_coll));
  EXPECT_LE(best(rb.front, Objective::p_coll) - worst - kRounding, best(rf.front, Objective::p_coll));
}

// The automatic window at its default prunes nothing on the paper's scenarios (their off-beliefs
// die whole at a wall, or not at all); K = 4 and auto at 0.9 prune on every one that collides.
// The warehouse patrol, which sets the automatic window, is compared with its full triangle.
INSTANTIATE_TEST_SUITE_P(ShippedScenarios, BoundedFront,
                         ::testing::Values(std::pair{"tiny", "auto"}, std::pair{"tiny", "2"},
                                           std::pair{"unicycle-open", "auto"}, std::pair{"unicycle-open", "4"},
                                           std::pair{"unicycle-narrow", "auto"}, std::pair{"unicycle-narrow", "4"},
                                           std::pair{"unicycle-winding", "auto"}, std::pair{"unicycle-winding", "4"},
                                           std::pair{"unicycle-winding", "auto:0.9"}, std::pair{"rover", "auto"},
                                           std::pair{"rover", "4"}, std::pair{"hardware-ipc", "auto"},
                                           std::pair{"hardware-ipc", "4"}, std::pair{"hardware-ipc2", "4"},
                                           std::pair{"warehouse-patrol", "auto"}),
                         [](const auto& info) {
                           std::string s = std::string(info.param.first) + "_" + info.param.second;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

// The schedule's path view stops where the window does, instead of following unbuilt states.
TEST(BoundedSchedule, PathViewStopsAtTheWindow) {
  const Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml");
  BuildOptions o;
  o.particles = 100;
  o.show_progress = false;
  o.window = parse_window("2");
  const TriangularMdp mdp = build_mdp(sc, o);
  const ParetoReport r = make_pareto_report(mdp, compute_pareto_front(mdp, scenario_objectives(sc)));
  ASSERT_TRUE(r.sigma_off.has_value());
  const std::string view =
      schedule_trajectory_view(mdp, schedule_from_policy(mdp, Policy::deterministic(mdp, r.sigma_off->choice)));
  EXPECT_NE(view.find("   3    0  -"), std::string::npos) << view;
  EXPECT_NE(view.find("beyond the bounded window"), std::string::npos) << view;
  EXPECT_EQ(view.find("waypoint -1"), std::string::npos) << view;
}

}  // namespace
}  // namespace tradeoff
