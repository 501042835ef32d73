// Benchmarks of the abstraction: the particle kernel's particle-steps per second for each model,
// on a time-triggered law and on a triggered one, and the MDP build time of every shipped
// scenario at N = 1,000 and N = 10,000 particles.
// Run: build/bench/abstraction_bench [--benchmark_filter=kernel/]  (kernel/*/auto/: what runs here;
// kernel_partial/: the same laws with sensors that measure part of the state)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "abstraction/kernel_isa.h"
#include "abstraction/law_simulator.h"
#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"

namespace tradeoff {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// One law on N particles from B~_0, repeated; with one covariance per particle (the unicycle's
// and rover's default) or one shared along the nominal; by the kernel built for `isa` ("auto":
// the one the tool would choose here). The law is time-triggered (odometry only) or, with
// `triggered`, the on-law: localization on until the trigger of eq. (termrule), which is what
// most of an abstraction's particle-steps run (several times a time-triggered law's length,
// particles stopping one by one).
void kernel_law(benchmark::State& state, const std::string& scenario, bool per_particle_covariance,
                const std::string& isa, bool triggered, bool partial = false) {
  if (isa != "auto") {
    bool runs = false;
    for (KernelIsa k : available_kernel_isas()) runs = runs || isa == kernel_isa_name(k);
    if (!runs) {
      state.SkipWithError("this instruction set is not built or not supported by this CPU");
      return;
    }
  }
  setenv("TRADEOFF_KERNEL_ISA", isa.c_str(), 1);
  Scenario sc = load_scenario(scenario_path(scenario));
  if (partial) {  // wheel odometry and compass, and a position fix: the filter's partial-H path
    sc.odometry.measures = {2, 3};
    sc.modules[0].sensor.measures = {0, 1};
  }
  const SimulationSetup setup(sc);
  unsetenv("TRADEOFF_KERNEL_ISA");
  state.SetLabel(kernel_isa_name(setup.simulator.kernel_isa()));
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
    const LawPhase ph = triggered ? setup.on_phase(0) : setup.law_phase(1);
    std::uint64_t counter = 0;
    const RandomStream proc(StreamKey{1, 0, 0, 2}, StreamPurpose::process);
    const RandomStream meas(StreamKey{1, 0, 0, 2}, StreamPurpose::measurement);
    steps += setup.simulator.run(b, ph, proc, meas, counter, active, ledger, nullptr);
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void kernel(benchmark::State& state, const std::string& scenario, bool per_particle_covariance,
            const std::string& isa) {
  kernel_law(state, scenario, per_particle_covariance, isa, false);
}

void kernel_triggered(benchmark::State& state, const std::string& scenario, const std::string& isa) {
  kernel_law(state, scenario, true, isa, true);
}

// The same laws with odometry measuring [v, theta] and localization [x1, x2] (partial H).
void kernel_partial(benchmark::State& state, const std::string& scenario, bool triggered) {
  kernel_law(state, scenario, true, "auto", triggered, true);
}

// The MDP build of a several-module scenario against the same scenario with only module `keep`
// (-1: all of them): what scheduling the modules jointly costs over scheduling one.
void build_modules(benchmark::State& state, const std::string& scenario, int keep) {
  if (!std::filesystem::exists(scenario_path(scenario))) {
    state.SkipWithError("scenario not shipped");
    return;
  }
  Scenario sc = load_scenario(scenario_path(scenario));
  if (keep >= 0) sc.modules = {sc.module(keep)};
  BuildOptions o;
  o.particles = static_cast<std::uint64_t>(state.range(0));
  o.threads = 2;
  o.show_progress = false;
  BuildStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(build_mdp(sc, o, &stats));
  state.counters["particle_steps_per_s"] = stats.particle_steps_per_s();
  state.counters["build_s"] = stats.build_time_s;
}

void build(benchmark::State& state, const std::string& scenario) { build_modules(state, scenario, -1); }

#define TRADEOFF_KERNEL_BENCH(isa)                                                                       \
  BENCHMARK_CAPTURE(kernel, unicycle_per_particle/isa, std::string("tiny"), true, std::string(#isa))        \
      ->Arg(10000)->Unit(benchmark::kMillisecond);                                                          \
  BENCHMARK_CAPTURE(kernel, unicycle_shared/isa, std::string("tiny"), false, std::string(#isa))             \
      ->Arg(10000)->Unit(benchmark::kMillisecond);                                                          \
  BENCHMARK_CAPTURE(kernel, rover_per_particle/isa, std::string("rover"), true, std::string(#isa))          \
      ->Arg(10000)->Unit(benchmark::kMillisecond);                                                          \
  BENCHMARK_CAPTURE(kernel, rover_shared/isa, std::string("rover"), false, std::string(#isa))               \
      ->Arg(10000)->Unit(benchmark::kMillisecond);                                                          \
  BENCHMARK_CAPTURE(kernel, linear2d/isa, std::string("hardware-ipc"), false, std::string(#isa))            \
      ->Arg(10000)->Unit(benchmark::kMillisecond)
// kernel/<model>/auto/N is what the tool runs here; the others compare the instruction sets.
BENCHMARK_CAPTURE(kernel, unicycle_per_particle/auto, std::string("tiny"), true, std::string("auto"))
    ->Arg(512)->Arg(2048)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, rover_per_particle/auto, std::string("rover"), true, std::string("auto"))
    ->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel, linear2d/auto, std::string("hardware-ipc"), false, std::string("auto"))
    ->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel_triggered, unicycle_on_law/auto, std::string("unicycle-winding"), std::string("auto"))
    ->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel_triggered, rover_on_law/auto, std::string("rover"), std::string("auto"))
    ->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel_partial, unicycle_per_particle_partial_h/auto, std::string("tiny"), false)
    ->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(kernel_partial, unicycle_on_law_partial_h/auto, std::string("unicycle-winding"), true)
    ->Arg(10000)->Unit(benchmark::kMillisecond);
TRADEOFF_KERNEL_BENCH(generic);
TRADEOFF_KERNEL_BENCH(avx2);
TRADEOFF_KERNEL_BENCH(avx512);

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
// build_modules/delivery_rover/{both, module_0, module_1}: the two-module delivery rover and the
// same scenario with each of its modules alone.
BENCHMARK_CAPTURE(build_modules, delivery_rover/both, std::string("delivery-rover"), -1)
    ->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_CAPTURE(build_modules, delivery_rover/module_0, std::string("delivery-rover"), 0)
    ->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_CAPTURE(build_modules, delivery_rover/module_1, std::string("delivery-rover"), 1)
    ->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace tradeoff

BENCHMARK_MAIN();
