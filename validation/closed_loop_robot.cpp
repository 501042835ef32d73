#include "validation/closed_loop_robot.h"

#include <algorithm>
#include <array>
#include <string>
#include <tuple>

#include "abstraction/geometry.h"
#include "abstraction/law_simulator.h"
#include "abstraction/random_stream.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

// Records the true position every `decimation` steps of the whole run.
class TraceRecorder {
 public:
  TraceRecorder(std::vector<TrajectoryPoint>& out, int decimation, double dt_s)
      : out_(out), decimation_(decimation < 1 ? 1 : decimation), dt_s_(dt_s) {}
  void on_step(double x_m, double y_m, bool localization_on, bool booting, std::uint8_t module) {
    ++step_;
    last_ = {static_cast<double>(step_) * dt_s_, x_m, y_m,
             localization_on ? LocalizationStatus::on
                             : (booting ? LocalizationStatus::booting : LocalizationStatus::off),
             localization_on || booting ? module : std::uint8_t{0}};
    last_written_ = step_ % static_cast<std::uint64_t>(decimation_) == 0;
    if (last_written_) out_.push_back(last_);
  }
  void finish() {
    if (!last_written_ && step_ > 0) out_.push_back(last_);
  }

 private:
  std::vector<TrajectoryPoint>& out_;
  int decimation_;
  double dt_s_;
  std::uint64_t step_ = 0;
  TrajectoryPoint last_{};
  bool last_written_ = true;
};

// Hands the kernel's steps of the recorded robots (the block's first slots) to their recorders.
class TraceObserver : public StepObserver {
 public:
  explicit TraceObserver(std::vector<TraceRecorder>& recorders) : recorders_(recorders) {}
  void on_step(std::uint32_t slot, double x_m, double y_m, bool localization_on, bool booting) override {
    if (slot < recorders_.size()) recorders_[slot].on_step(x_m, y_m, localization_on, booting, module_);
  }
  // The module of the action the kernel runs next (what it switches on).
  void set_module(int module) { module_ = static_cast<std::uint8_t>(module); }

 private:
  std::vector<TraceRecorder>& recorders_;
  std::uint8_t module_ = 0;
};

// Where one robot of the block is: its decision state s_i^j, its sensor clock (steps since the
// last measurement, which the kernel shares among the robots it runs together) and how many
// actions it has drawn.
struct Cursor {
  int i = 0, j = 0, m = 0;
  int steps_since_measurement = 0;
  std::uint32_t decisions = 0;
  bool done = false;
};

// A robot at decision point i with the action it drew.
struct Pending {
  int j, m, steps_since_measurement;
  ScheduleChoice choice;
  std::uint32_t slot;
  // Robots with equal group keys run their action together in the kernel's lanes.
  auto group_key() const {
    return std::tuple(j, m, steps_since_measurement, static_cast<int>(choice.action), choice.module);
  }
  auto key() const { return std::tuple_cat(group_key(), std::tuple(slot)); }
};

void check_action(const SimulationSetup& setup, const Schedule& schedule, int n, int i, int j, int m,
                  const ScheduleChoice& choice) {
  const Action a = choice.action;
  if (choice.module < 0 || choice.module >= setup.modules())
    throw InputError("schedule", 0, schedule.choice_label(choice), "the scenario has no such module");
  if (a == Action::on && i > 0 && choice.module != m)
    throw InputError("schedule", 0, schedule.choice_label(choice),
                     "`" + schedule.choice_label(choice) + "` at " + schedule.state_label(i, j, m) +
                         " (the module on there is " + schedule.module_names().at(static_cast<std::size_t>(m)) +
                         "; another module must boot first)");
  if (a == Action::end) {
    if (i != n)
      throw InputError("schedule", 0, "end", "`end` before the last decision point (i=" + std::to_string(i) + ")");
    return;
  }
  if (i >= n) throw InputError("schedule", 0, "end", "the last decision point must take `end`");
  if (a == Action::on && j != i)
    throw InputError("schedule", 0, "on",
                     "`on` at s_" + std::to_string(i) + "^" + std::to_string(j) + " (localization must boot first)");
  if (a == Action::sbo && !setup.offers_sbo(i, j, choice.module))
    throw InputError("schedule", 0, schedule.choice_label(choice),
                     "`" + schedule.choice_label(choice) + "` is not offered at " + schedule.state_label(i, j, m));
  if (a != Action::on && a != Action::off && a != Action::sbo)
    throw InputError("schedule", 0, action_name(a), "not an action of a triangular MDP's decision state");
}

}  // namespace

const char* localization_status_name(LocalizationStatus s) {
  switch (s) {
    case LocalizationStatus::off: return "off";
    case LocalizationStatus::booting: return "booting";
    case LocalizationStatus::on: return "on";
  }
  return "off";
}

double RobotOutcome::duration_s(const Scenario& sc) const { return sc.dt_s * static_cast<double>(steps_total); }

double RobotOutcome::energy_loc_j(const Scenario& sc) const {
  if (module_steps_boot.empty()) {
    const LocalizationModule& m = sc.module(0);
    return sc.dt_s * (m.boot_energy_j / m.boot_time_s * static_cast<double>(steps_boot) +
                      m.on_power_w * static_cast<double>(steps_on));
  }
  double watt_steps = 0.0;
  for (std::size_t k = 0; k < module_steps_boot.size(); ++k) {
    const LocalizationModule& m = sc.module(static_cast<int>(k));
    watt_steps += m.boot_energy_j / m.boot_time_s * static_cast<double>(module_steps_boot[k]) +
                  m.on_power_w * static_cast<double>(module_steps_on[k]);
  }
  return sc.dt_s * watt_steps;
}

double RobotOutcome::energy_j(const Scenario& sc) const { return sc.base_power_w * duration_s(sc) + energy_loc_j(sc); }

ScheduleChoice draw_choice(const Schedule& schedule, int i, int j, int m, double u) {
  const std::span<const double> dist = schedule.row(i, j, m);
  double cumulative = 0.0;
  int last_positive = -1;
  for (std::size_t k = 0; k < dist.size(); ++k) {
    if (dist[k] <= 0.0) continue;
    last_positive = static_cast<int>(k);
    cumulative += dist[k];
    if (u <= cumulative) return schedule.column_choice(static_cast<int>(k));
  }
  if (last_positive < 0)
    throw InputError("schedule", 0,
                     "i=" + std::to_string(i) + ",j=" + std::to_string(j) +
                         (schedule.modules() > 1 && j > 0 ? ",m=" + schedule.module_names()[static_cast<std::size_t>(m)]
                                                          : std::string()),
                     "no action has positive probability");
  return schedule.column_choice(last_positive);  // rounding of the sum
}

Action draw_action(const Schedule& schedule, int i, int j, double u) { return draw_choice(schedule, i, j, 0, u).action; }

std::vector<RobotOutcome> simulate_robots(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                                          std::uint64_t seed, std::uint64_t first_run, std::size_t count,
                                          std::vector<std::vector<TrajectoryPoint>>* traces, int decimation) {
  const int n = sc.waypoint_count();
  if (schedule.waypoints() != n)
    throw InputError("schedule", 0, "i",
                     "the schedule has " + std::to_string(schedule.waypoints()) + " decision points, the scenario " +
                         std::to_string(n) + " waypoints");
  if (first_run + count > kMaxValidationRuns)
    throw InputError("command line", 0, "--runs", "expected at most " + std::to_string(kMaxValidationRuns) + " runs");
  const RandomStream act(StreamKey{seed, 0, 0, kValidationActionCode}, StreamPurpose::action);

  // s_0^0: x = x_hat = x~_0, P = 0, localization on (its boot is not charged). Every robot keeps
  // its own covariance: their measurement histories differ (on-laws end at their own trigger).
  const int dim = setup.dynamics.dim();
  BeliefParticles b;
  b.resize(dim, count);
  for (int d = 0; d < dim; ++d) {
    std::fill(b.x[d].begin(), b.x[d].end(), setup.chain.initial[d]);
    std::fill(b.xh[d].begin(), b.xh[d].end(), setup.chain.initial[d]);
  }
  b.P = Cov::Zero(dim, dim);
  b.set_per_particle_covariance(b.P);
  b.nominal = setup.chain.initial;
  b.stream_offset = static_cast<std::uint32_t>(first_run);
  ParticleLedger ledger;  // over the whole run, never reset
  ledger.reset(count);

  std::vector<TraceRecorder> recorders;
  if (traces) {
    traces->resize(std::min(traces->size(), count));
    recorders.reserve(traces->size());
    for (auto& trace : *traces) {
      trace.clear();
      trace.push_back({0.0, setup.chain.initial[0], setup.chain.initial[1], LocalizationStatus::on});
      recorders.emplace_back(trace, decimation, sc.dt_s);
    }
  }
  TraceObserver observer(recorders);
  StepObserver* const watch = recorders.empty() ? nullptr : &observer;

  std::vector<RobotOutcome> out(count);
  // With two or more modules each action's boot and on steps are charged to its module.
  const bool modular = setup.modules() > 1;
  std::vector<std::array<std::uint64_t, 2>> bracket_before(modular ? count : 0);
  if (modular)
    for (RobotOutcome& o : out) {
      o.module_steps_boot.assign(static_cast<std::size_t>(setup.modules()), 0);
      o.module_steps_on.assign(static_cast<std::size_t>(setup.modules()), 0);
    }
  if (schedule.modules() != setup.modules() || (modular && schedule.module_names() != sc.mdp_module_names())) {
    auto list = [](const std::vector<std::string>& names) {
      std::string out;
      for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
      return names.empty() ? std::string("one module") : out;
    };
    throw InputError("schedule", 0, "m",
                     "the schedule's localization modules (" + list(schedule.module_names()) +
                         ") are not the scenario's (" + list(sc.mdp_module_names()) + ")");
  }
  std::vector<Cursor> cursor(count);
  std::vector<Pending> here;
  std::vector<std::uint32_t> active, group;
  std::vector<std::uint32_t> timeouts_before;
  std::uint64_t timeouts_ignored = 0;
  // Decision points in order: every action moves a robot to a larger i.
  for (int i = 0; i <= n; ++i) {
    here.clear();
    for (std::uint32_t r = 0; r < count; ++r) {
      Cursor& c = cursor[r];
      if (c.done || c.i != i) continue;
      out[r].final_i = i;
      out[r].final_j = c.j;
      out[r].final_m = c.m;
      const ScheduleChoice choice = draw_choice(schedule, i, c.j, c.m, act.uniform(b.stream_offset + r, c.decisions++));
      check_action(setup, schedule, n, i, c.j, c.m, choice);
      if (choice.action == Action::end) {
        out[r].reached_target = point_in_polygon(sc.workspace.target, b.x[0][r], b.x[1][r]);
        c.done = true;
        continue;
      }
      here.push_back(Pending{c.j, c.m, c.steps_since_measurement, choice, r});
    }
    std::sort(here.begin(), here.end(), [](const Pending& x, const Pending& y) { return x.key() < y.key(); });
    for (std::size_t g = 0; g < here.size();) {
      const Pending& first = here[g];
      group.clear();
      for (; g < here.size() && here[g].group_key() == first.group_key(); ++g)
        group.push_back(here[g].slot);
      timeouts_before.clear();
      for (std::uint32_t r : group) timeouts_before.push_back(ledger.timeouts[r]);
      const Action action = first.choice.action;
      const int module = first.choice.module;
      if (modular)
        for (std::uint32_t r : group) {
          bracket_before[r][0] = ledger.steps_boot[r];
          bracket_before[r][1] = ledger.steps_on[r];
        }
      observer.set_module(module);
      const LawSimulator& simulator = setup.simulator_for(module);

      const RandomStream proc(StreamKey{seed, 0, static_cast<std::uint32_t>(i), kValidationProcessCode},
                              StreamPurpose::validation);
      const RandomStream meas(StreamKey{seed, 0, static_cast<std::uint32_t>(i), kValidationMeasurementCode},
                              StreamPurpose::validation);
      b.steps_since_measurement = first.steps_since_measurement;
      std::uint64_t step_counter = 0;
      active = group;
      int next_i = i + 1, next_j = first.j, next_m = first.m;
      if (action == Action::on) {
        simulator.run(b, setup.on_phase(i, module), proc, meas, step_counter, active, ledger, &timeouts_ignored, watch);
        next_j = i + 1;
        next_m = module;
      } else if (action == Action::off) {
        simulator.run(b, setup.law_phase(i + 1), proc, meas, step_counter, active, ledger, &timeouts_ignored, watch);
      } else {  // sbo: odometry while booting, then on until law m's trigger
        const std::vector<LawPhase> laws = setup.sbo_phases(i, module);
        for (std::size_t k = 0; k < laws.size() && !active.empty(); ++k)
          simulator.run(b, laws[k], proc, meas, step_counter, active, ledger, &timeouts_ignored, watch);
        next_i = next_j = laws.back().law;
        next_m = module;
      }
      if (modular)
        for (std::uint32_t r : group) {
          out[r].module_steps_boot[static_cast<std::size_t>(module)] += ledger.steps_boot[r] - bracket_before[r][0];
          out[r].module_steps_on[static_cast<std::size_t>(module)] += ledger.steps_on[r] - bracket_before[r][1];
        }
      // A triggered law ends right after a measurement (clock 0); a time-triggered one, or a
      // timeout, leaves the clock the kernel shared.
      for (std::size_t q = 0; q < group.size(); ++q) {
        const std::uint32_t r = group[q];
        Cursor& c = cursor[r];
        if (ledger.collided[r]) {
          c.done = true;
          out[r].collided = true;
          continue;
        }
        const bool timed_out = ledger.timeouts[r] != timeouts_before[q];
        c.i = next_i;
        c.j = next_j;
        c.m = next_m;
        c.steps_since_measurement = action == Action::off || timed_out ? b.steps_since_measurement : 0;
      }
    }
  }
  for (std::size_t r = 0; r < count; ++r) {
    out[r].steps_total = ledger.steps_total[r];
    out[r].steps_boot = ledger.steps_boot[r];
    out[r].steps_on = ledger.steps_on[r];
    out[r].timeouts = ledger.timeouts[r];
  }
  for (TraceRecorder& rec : recorders) rec.finish();
  return out;
}

RobotOutcome simulate_robot(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                            std::uint64_t seed, std::uint64_t run_index, std::vector<TrajectoryPoint>* trace,
                            int decimation) {
  std::vector<std::vector<TrajectoryPoint>> traces(trace ? 1 : 0);
  const RobotOutcome out = simulate_robots(sc, setup, schedule, seed, run_index, 1, trace ? &traces : nullptr,
                                           decimation)
                               .front();
  if (trace) *trace = std::move(traces.front());
  return out;
}

}  // namespace tradeoff
