// Benchmarks of the abstraction: the particle kernel's particle-steps per second for each model,
// and the MDP build time of every shipped scenario at N = 1,000 and N = 10,000 particles.
// Run: build/bench/abstraction_bench [--benchmark_filter=Kernel]
#include <benchmark/benchmark.h>

#include <filesystem>

#include "abstraction/law_simulator.h"
#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"

namespace tradeoff {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// One time-triggered law (odometry only) on N particles from B~_0, repeated; with one covariance
// per particle (the unicycle's and rover's default) or one shared along the nominal.
void kernel(benchmark::State& state, const std::string& scenario, bool per_particle_covariance) {
  const Scenario sc = load_scenario(scenario_path(scenario));
  const SimulationSetup setup(sc);
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const int dim = setup.dynamics.dim();
  std::uint64_t steps = 0;
  for (auto _ : state) {
    BeliefParticles b;
    b.resize(dim, n);
    for (int d = 0; d < dim; ++d) {
      std::fill(b.x[d].begin(), b.x[d].end(), setup.chain.initial[d]);
      std::fill(b.xh[d].begin(), b.xh[d].end(), setup.chain.initial[d]);
    }
    b.P = Cov::Zero(dim, dim);
    if (per_particle_covariance) b.set_per_particle_covariance(b.P);
    b.nominal = setup.chain.initial;
    std::vector<std::uint32_t> active(n);
    for (std::size_t p = 0; p < n; ++p) active[p] = static_cast<std::uint32_t>(p);
    ParticleLedger ledger;
    ledger.reset(n);
    LawPhase ph;
    ph.law = 1;
    ph.wx = sc.waypoints[0].x_m;
    ph.wy = sc.waypoints[0].y_m;
    ph.fixed_steps = setup.chain.law(1).delta_steps;
    std::uint64_t counter = 0;
    const RandomStream proc(StreamKey{1, 0, 0, 2}, StreamPurpose::process);
    const RandomStream meas(StreamKey{1, 0, 0, 2}, StreamPurpose::measurement);
    steps += setup.simulator.run(b, ph, proc, meas, counter, active, ledger, nullptr);
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void build(benchmark::State& state, const std::string& scenario) {
  if (!std::filesystem::exists(scenario_path(scenario))) {
    state.SkipWithError("scenario not shipped");
    return;
  }
  const Scenario sc = load_scenario(scenario_path(scenario));
  BuildOptions o;
  o.particles = static_cast<std::uint64_t>(state.range(0));
  o.threads = 2;
  o.show_progress = false;
  BuildStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(build_mdp(sc, o, &stats));
  state.counters["particle_steps_per_s"] = stats.particle_steps_per_s();
  state.counters["build_s"] = stats.build_time_s;
}

BENCHMARK_CAPTURE(kernel, unicycle_per_particle, std::string("tiny"), true)->Arg(512)->Arg(2048)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, unicycle_shared, std::string("tiny"), false)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, rover_per_particle, std::string("rover"), true)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, rover_shared, std::string("rover"), false)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, linear2d, std::string("hardware-ipc"), false)->Arg(10000)->Unit(benchmark::kMillisecond);

#define TRADEOFF_BUILD_BENCH(label, file)                                                   \
  BENCHMARK_CAPTURE(build, label, std::string(file))                                       \
      ->Arg(1000)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime()
TRADEOFF_BUILD_BENCH(tiny, "tiny");
TRADEOFF_BUILD_BENCH(unicycle_open, "unicycle-open");
TRADEOFF_BUILD_BENCH(unicycle_narrow, "unicycle-narrow");
TRADEOFF_BUILD_BENCH(unicycle_winding, "unicycle-winding");
TRADEOFF_BUILD_BENCH(rover, "rover");
TRADEOFF_BUILD_BENCH(hardware_ipc, "hardware-ipc");
TRADEOFF_BUILD_BENCH(hardware_ipc2, "hardware-ipc2");

}  // namespace
}  // namespace tradeoff

BENCHMARK_MAIN();
