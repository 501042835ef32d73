// Speed of planning a sweep: 1,000 designs of the hardware route (10 x 10 x 10 axes over the
// localization module and the base power) expanded, resolved and checked by the scenario loader,
// as `tradeoff sweep` does before anything runs; with the spliced text and with the YAML tree.
#include <benchmark/benchmark.h>

#include "sweep/design_plan.h"
#include "sweep/sweep_spec.h"

namespace {

using namespace tradeoff::sweep;

const std::string kBase = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/hardware-ipc.yaml";

void plan(benchmark::State& state, const std::string& axes) {
  const SweepSpec spec = load_sweep_spec_text("base: " + kBase + "\naxes:\n" + axes, "bench.yaml", ".");
  std::size_t designs = 0;
  for (auto _ : state) {
    const SweepPlan p = plan_sweep(spec);
    designs = p.designs.size();
    benchmark::DoNotOptimize(p.designs.data());
  }
  state.counters["designs"] = static_cast<double>(designs);
  state.counters["designs_per_s"] =
      benchmark::Counter(static_cast<double>(designs) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Every value replaces a plain scalar of the base file: the base text with values spliced in.
void BM_Plan1000Spliced(benchmark::State& state) {
  plan(state,
       "  localization_module.on_power_w: {from: 1, to: 10, step: 1}\n"
       "  localization_module.boot_time_s: {from: 1, to: 10, step: 1}\n"
       "  power.base_w: {from: 30, to: 48, step: 2}\n");
}
// A field the base does not spell out (abstraction.window): the tree is set and emitted.
void BM_Plan1000Emitted(benchmark::State& state) {
  plan(state,
       "  localization_module.on_power_w: {from: 1, to: 10, step: 1}\n"
       "  localization_module.boot_time_s: {from: 1, to: 10, step: 1}\n"
       "  abstraction.window: {from: 1, to: 10, step: 1}\n");
}

BENCHMARK(BM_Plan1000Spliced)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan1000Emitted)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
