// Speed of the closed-loop validation: robots per second on scenarios/tiny.yaml under sigma_on
// and sigma_off (the two extremes: every law trigger-ended vs. every law time-ended).
#include <benchmark/benchmark.h>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "solver/policy.h"
#include "solver/reference_schedules.h"
#include "solver/schedule.h"
#include "validation/monte_carlo.h"

namespace {

using namespace tradeoff;

struct Fixture {
  Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml");
  SimulationSetup setup{sc};
  TriangularMdp mdp = [this] {
    BuildOptions o;
    o.particles = 200;
    o.threads = 1;
    o.show_progress = false;
    return build_mdp(sc, o);
  }();
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void run(benchmark::State& state, bool on) {
  Fixture& f = fixture();
  const Schedule s = schedule_from_policy(
      f.mdp, Policy::deterministic(f.mdp, on ? sigma_on_choices(f.mdp) : sigma_off_choices(f.mdp)));
  MonteCarloOptions mc;
  mc.runs = 1000;
  mc.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    ValidationResult r = run_monte_carlo(f.sc, f.setup, s, ObjectiveValues{}, mc);
    benchmark::DoNotOptimize(r.p_targ);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mc.runs));
}

void BM_ValidationSigmaOn(benchmark::State& state) { run(state, true); }
void BM_ValidationSigmaOff(benchmark::State& state) { run(state, false); }

}  // namespace

BENCHMARK(BM_ValidationSigmaOn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidationSigmaOff)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
