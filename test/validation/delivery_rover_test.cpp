// The shipped two-module scenario in the closed loop: the reference schedules of both modules
// (the GNSS on everywhere, the lidar on everywhere) and the schedule that hands over from one
// to the other agree with their predictions under the two-error verdict, at reduced particles.
#include <gtest/gtest.h>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "solver/objective.h"
#include "solver/off_path.h"
#include "solver/policy.h"
#include "solver/prediction_error.h"
#include "solver/query.h"
#include "solver/reference_schedules.h"
#include "solver/schedule.h"
#include "validation/monte_carlo.h"

namespace tradeoff {
namespace {

TEST(DeliveryRover, ClosedLoopAgreesWithThePredictionsOfBothModulesAndTheirHandOver) {
  const Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/delivery-rover.yaml");
  ASSERT_EQ(sc.module_count(), 2);
  BuildOptions b;
  b.particles = 2000;
  b.threads = 2;
  b.show_progress = false;
  const TriangularMdp mdp = build_mdp(sc, b);
  const SimulationSetup setup(sc);
  std::vector<std::pair<std::string, Policy>> schedules = {
      {"sigma_on:gnss", Policy::deterministic(mdp, sigma_on_choices(mdp, 0))},
      {"sigma_on:lidar", Policy::deterministic(mdp, sigma_on_choices(mdp, 1))}};
  Query q;  // the cheapest schedule with P_targ >= 0.95: it uses both modules
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, 0.95}};
  const QueryResult r = solve_query(mdp, q);
  ASSERT_EQ(r.status, QueryStatus::optimal);
  schedules.push_back({"joint", r.policy});
  {  // which modules the joint schedule switches on where it goes
    const std::vector<bool> reached = states_reached(mdp, r.policy);
    bool used[2] = {false, false};
    for (StateId s = 0; s < mdp.state_count(); ++s) {
      if (!reached[s] || mdp.state(s).kind != StateKind::decision) continue;
      for (std::size_t k = 0; k < mdp.state(s).choices.size(); ++k) {
        const Choice& c = mdp.state(s).choices[k];
        if (r.policy.probability(s, k) > 0.01 && (c.action == Action::on || c.action == Action::sbo))
          used[c.module] = true;
      }
    }
    EXPECT_TRUE(used[0] && used[1]) << "the joint schedule uses gnss " << used[0] << ", lidar " << used[1];
  }
  MonteCarloOptions o;
  o.runs = 4000;
  o.threads = 2;
  o.recorded_runs = 0;
  std::size_t checked = 0;
  for (const auto& [name, policy] : schedules) {
    SCOPED_TRACE(name);
    const Schedule schedule = schedule_from_policy(mdp, policy);
    const Prediction prediction = predict(mdp, policy_from_schedule(mdp, schedule));
    ValidationResult v = run_monte_carlo(sc, setup, schedule, prediction.value, o);
    v.predicted_se = prediction.se;
    for (Objective obj : {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_energy_loc}) {
      EXPECT_TRUE(v.consistent(obj)) << objective_name(obj) << ": predicted " << v.predicted.get(obj) << " +- "
                                     << v.predicted_se.get(obj) << ", simulated " << v.simulated(obj).estimate;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12u);
}

}  // namespace
}  // namespace tradeoff
