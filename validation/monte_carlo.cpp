#include "validation/monte_carlo.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "common/input_error.h"
#include "common/memory_budget.h"
#include "common/memory.h"
#include "common/progress.h"
#include "common/worker_threads.h"

namespace tradeoff {

const Interval& ValidationResult::simulated(Objective o) const {
  switch (o) {
    case Objective::p_targ: return p_targ;
    case Objective::p_coll: return p_coll;
    case Objective::e_energy: return energy_j;
    case Objective::e_energy_loc: return energy_loc_j;
    case Objective::e_duration: return duration_s;
  }
  return p_targ;
}

std::vector<Objective> ValidationResult::outside_interval() const {
  std::vector<Objective> out;
  for (Objective o : all_objectives())
    if (!simulated(o).contains(predicted.get(o))) out.push_back(o);
  return out;
}

bool prediction_consistent(const Interval& sim, double p, double se_p) {
  if (!std::isfinite(se_p)) return sim.contains(p);
  const double se_sim = sim.half_width() / kZ95;
  const double allowed = kZ95 * std::sqrt(se_p * se_p + se_sim * se_sim);
  // The rounding tolerance of Interval::contains, for quantities both sides know exactly.
  return std::abs(p - sim.estimate) <= allowed + 1e-9 * (1.0 + std::abs(p));
}

bool ValidationResult::consistent(Objective o) const {
  return prediction_consistent(simulated(o), predicted.get(o), predicted_se.get(o));
}

bool ValidationResult::robust_respected(Objective o) const {
  const double b = robust_bound.get(o), v = simulated(o).estimate;
  if (!std::isfinite(b)) return true;
  return is_maximized(o) ? v >= b : v <= b;
}

std::vector<Objective> ValidationResult::held_out_inconsistent() const {
  std::vector<Objective> out;
  if (!held_out) return out;
  for (Objective o : all_objectives())
    if (!prediction_consistent(simulated(o), held_out->value.get(o), held_out->se.get(o))) out.push_back(o);
  return out;
}

std::vector<Objective> ValidationResult::inconsistent() const {
  std::vector<Objective> out;
  for (Objective o : all_objectives())
    if (!consistent(o)) out.push_back(o);
  return out;
}

namespace {

// Mean and sum of squared deviations of per-run values, summed in run order (deterministic).
Interval mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return mean_interval(mean, ss, v.size());
}

// Steps between two recorded trajectory points: record_interval_s, widened on long missions so
// that a run's nominal duration gives at most kMaxNominalTracePoints points (the figures of a
// 300-waypoint patrol stay a few MB; every shipped paper scenario keeps the plain interval).
constexpr double kMaxNominalTracePoints = 1000.0;
int trace_decimation(const Scenario& sc, const SimulationSetup& setup, const MonteCarloOptions& options) {
  double nominal_steps = 0.0;
  for (const NominalLaw& law : setup.chain.laws) nominal_steps += static_cast<double>(law.delta_steps);
  const double plain = std::max(1.0, std::round(options.record_interval_s / sc.dt_s));
  return static_cast<int>(std::min(1e6, std::max(plain, std::ceil(nominal_steps / kMaxNominalTracePoints))));
}

}  // namespace

std::vector<MemoryPart> validation_memory_parts(const Scenario& sc, const SimulationSetup& setup,
                                                const MonteCarloOptions& options) {
  auto bytes = [](double b) {
    return b >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(b);
  };
  const double runs = static_cast<double>(options.runs);
  const double per_run = static_cast<double>(sizeof(RobotOutcome) + 3 * sizeof(double));
  // The longest run: every law to its timeout (or its nominal duration), plus a boot.
  int boot_steps = 0;
  for (int m = 0; m < setup.modules(); ++m) boot_steps = std::max(boot_steps, setup.boot_steps_for(m));
  double steps = boot_steps;
  const double timeout_steps = sc.controller.timeout_s / sc.dt_s;
  for (const NominalLaw& law : setup.chain.laws) steps += std::max<double>(law.delta_steps, timeout_steps) + boot_steps;
  const double decimation = trace_decimation(sc, setup, options);
  const std::uint64_t recorded_runs = std::min<std::uint64_t>(options.recorded_runs, options.runs);
  const double traces = static_cast<double>(recorded_runs) * (steps / decimation + 2.0) * sizeof(TrajectoryPoint);
  const unsigned threads = std::max(1u, options.threads);
  const double blocks = static_cast<double>(threads) * (1u << 20);  // 512 robots' lanes
  return {{std::to_string(options.runs) + " closed-loop runs", bytes(runs * per_run), "command line", "--runs",
           "fewer runs"},
          {"the " + std::to_string(recorded_runs) + " recorded trajectories of the longest possible run (" +
               std::to_string(sc.waypoint_count()) + " waypoints, each law up to controller.timeout_s)",
           bytes(traces), sc.source_path, "trajectory.waypoints", "fewer waypoints or a shorter controller.timeout_s"},
          {"the lanes of " + std::to_string(threads) + " threads", bytes(blocks), "command line", "--threads",
           "fewer --threads"}};
}

std::size_t estimate_validation_memory_bytes(const Scenario& sc, const SimulationSetup& setup,
                                             const MonteCarloOptions& options) {
  return total_bytes(validation_memory_parts(sc, setup, options));
}

void check_validation_memory(const Scenario& sc, const SimulationSetup& setup, const MonteCarloOptions& options) {
  if (options.runs > kMaxValidationRuns)
    throw InputError("command line", 0, "--runs", "expected at most " + std::to_string(kMaxValidationRuns) + " runs");
  const std::size_t cap = options.max_memory_bytes > 0 ? options.max_memory_bytes : physical_memory_bytes() / 2;
  check_memory_budget(validation_memory_parts(sc, setup, options), cap);
}

ValidationResult run_monte_carlo(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                                 const ObjectiveValues& predicted, const MonteCarloOptions& options) {
  const std::uint64_t R = options.runs;
  if (R == 0) throw std::invalid_argument("run_monte_carlo: zero runs");
  check_validation_memory(sc, setup, options);
  std::vector<RobotOutcome> outcomes(R);
  ValidationResult res;
  res.runs = R;
  res.seed = options.seed;
  res.predicted = predicted;
  const std::size_t recorded = static_cast<std::size_t>(std::min<std::uint64_t>(options.recorded_runs, R));
  res.trajectories.resize(recorded);
  const int decimation = trace_decimation(sc, setup, options);

  Progress::set_enabled(options.show_progress);
  Progress progress("validation: robots simulated", R, "runs");
  if (R > kMaxValidationRuns)
    throw InputError("command line", 0, "--runs", "expected at most " + std::to_string(kMaxValidationRuns) + " runs");
  // Blocks of robots, each simulated through the whole schedule in the kernel's lanes. The
  // block size does not change any robot's outcome, only how well the lanes fill.
  const std::uint64_t block = 512;
  std::atomic<std::uint64_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (std::uint64_t begin; (begin = next.fetch_add(block)) < R;) {
        const std::uint64_t end = std::min(R, begin + block);
        std::vector<std::vector<TrajectoryPoint>> traces(begin < recorded ? std::min<std::uint64_t>(recorded, end) - begin : 0);
        const std::vector<RobotOutcome> block_out =
            simulate_robots(sc, setup, schedule, options.seed, begin, end - begin, traces.empty() ? nullptr : &traces,
                            decimation);
        std::copy(block_out.begin(), block_out.end(), outcomes.begin() + static_cast<std::ptrdiff_t>(begin));
        for (std::size_t t = 0; t < traces.size(); ++t) res.trajectories[begin + t] = std::move(traces[t]);
        progress.advance(end - begin);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = R;
    }
  };
  run_worker_threads(
      std::max(1u, options.threads), [&](unsigned) { worker(); }, [&] { next = R; });
  if (error) std::rethrow_exception(error);

  std::vector<double> e(R), el(R), d(R);
  for (std::uint64_t r = 0; r < R; ++r) {
    const RobotOutcome& o = outcomes[r];
    res.targ_count += o.reached_target ? 1 : 0;
    res.coll_count += o.collided ? 1 : 0;
    res.timeouts += o.timeouts;
    e[r] = o.energy_j(sc);
    el[r] = o.energy_loc_j(sc);
    d[r] = o.duration_s(sc);
  }
  res.trajectory_collided.resize(recorded);
  for (std::size_t r = 0; r < recorded; ++r) res.trajectory_collided[r] = outcomes[r].collided ? 1 : 0;
  res.p_targ = wilson_interval(res.targ_count, R);
  res.p_coll = wilson_interval(res.coll_count, R);
  res.energy_j = mean_of(e);
  res.energy_loc_j = mean_of(el);
  res.duration_s = mean_of(d);
  return res;
}

}  // namespace tradeoff
