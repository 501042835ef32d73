#include "validation/closed_loop_robot.h"

#include <optional>
#include <string>

#include "abstraction/belief_particles.h"
#include "abstraction/geometry.h"
#include "abstraction/law_simulator.h"
#include "abstraction/random_stream.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

// Records slot 0's true position every `decimation` steps of the whole run.
class TraceRecorder final : public StepObserver {
 public:
  TraceRecorder(std::vector<TrajectoryPoint>& out, int decimation, double dt_s)
      : out_(out), decimation_(decimation < 1 ? 1 : decimation), dt_s_(dt_s) {}
  void on_step(const BeliefParticles& b, bool localization_on, bool booting) override {
    ++step_;
    last_ = {static_cast<double>(step_) * dt_s_, b.x[0][0], b.x[1][0],
             localization_on ? LocalizationStatus::on
                             : (booting ? LocalizationStatus::booting : LocalizationStatus::off)};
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
  const LocalizationModule& m = sc.localization_module;
  return sc.dt_s * (m.boot_energy_j / m.boot_time_s * static_cast<double>(steps_boot) +
                    m.on_power_w * static_cast<double>(steps_on));
}

double RobotOutcome::energy_j(const Scenario& sc) const { return sc.base_power_w * duration_s(sc) + energy_loc_j(sc); }

Action draw_action(const Schedule& schedule, int i, int j, double u) {
  const auto& dist = schedule.distribution(i, j);
  double cumulative = 0.0;
  int last_positive = -1;
  for (std::size_t k = 0; k < dist.size(); ++k) {
    if (dist[k] <= 0.0) continue;
    last_positive = static_cast<int>(k);
    cumulative += dist[k];
    if (u <= cumulative) return Schedule::kActions[k];
  }
  if (last_positive < 0)
    throw InputError("schedule", 0, "i=" + std::to_string(i) + ",j=" + std::to_string(j),
                     "no action has positive probability");
  return Schedule::kActions[static_cast<std::size_t>(last_positive)];  // rounding of the sum
}

RobotOutcome simulate_robot(const Scenario& sc, const SimulationSetup& setup, const Schedule& schedule,
                            std::uint64_t seed, std::uint64_t run_index, std::vector<TrajectoryPoint>* trace,
                            int decimation) {
  const int n = sc.waypoint_count();
  if (schedule.waypoints() != n)
    throw InputError("schedule", 0, "i",
                     "the schedule has " + std::to_string(schedule.waypoints()) + " decision points, the scenario " +
                         std::to_string(n) + " waypoints");
  const auto lo = static_cast<std::uint32_t>(run_index & 0xffffffffu);
  const auto hi = static_cast<std::uint32_t>(run_index >> 32);
  const RandomStream proc(StreamKey{seed, lo, hi, kValidationProcessCode}, StreamPurpose::validation);
  const RandomStream meas(StreamKey{seed, lo, hi, kValidationMeasurementCode}, StreamPurpose::validation);
  const RandomStream act(StreamKey{seed, lo, hi, kValidationActionCode}, StreamPurpose::action);

  // s_0^0: x = x_hat = x~_0, P = 0, localization on (its boot is not charged).
  const int dim = setup.dynamics.dim();
  BeliefParticles b;
  b.resize(dim, 1);
  for (int d = 0; d < dim; ++d) b.x[d][0] = b.xh[d][0] = setup.chain.initial[d];
  b.P = Cov::Zero(dim, dim);
  b.nominal = setup.chain.initial;
  b.steps_since_measurement = 0;

  std::optional<TraceRecorder> recorder;
  if (trace) {
    trace->clear();
    trace->push_back({0.0, b.x[0][0], b.x[1][0], LocalizationStatus::on});
    recorder.emplace(*trace, decimation, sc.dt_s);
  }

  RobotOutcome out;
  ParticleLedger ledger;
  std::vector<std::uint32_t> active;
  std::uint64_t step_counter = 0;  // one clock for the whole run keys the noise streams
  std::uint64_t timeouts = 0;
  auto phase = [&](int law) {
    LawPhase ph;
    ph.law = law;
    const Point2 w = sc.waypoints[static_cast<std::size_t>(law - 1)];
    ph.wx = w.x_m;
    ph.wy = w.y_m;
    ph.fixed_steps = setup.chain.law(law).delta_steps;
    ph.q_target = &setup.chain.law(law).q;
    ph.observer = recorder ? &*recorder : nullptr;
    return ph;
  };
  // Runs one law on the robot; false if it collided.
  auto run_law = [&](const LawPhase& ph) {
    // The nominal only feeds the shared-covariance mode, unused here; keep it at the estimate.
    for (int d = 0; d < dim; ++d) b.nominal[d] = b.xh[d][0];
    active.assign(1, 0);
    ledger.reset(1);
    setup.simulator.run(b, ph, proc, meas, step_counter, active, ledger, &timeouts, true);
    out.steps_total += ledger.steps_total[0];
    out.steps_boot += ledger.steps_boot[0];
    out.steps_on += ledger.steps_on[0];
    return ledger.collided[0] == 0;
  };

  int i = 0, j = 0;
  std::uint64_t decision = 0;
  for (;;) {
    out.final_i = i;
    out.final_j = j;
    const Action a = draw_action(schedule, i, j, act.uniform(0, decision++));
    bool alive = true;
    if (a == Action::end) {
      if (i != n)
        throw InputError("schedule", 0, "end", "`end` before the last decision point (i=" + std::to_string(i) + ")");
      out.reached_target = point_in_polygon(sc.workspace.target, b.x[0][0], b.x[1][0]);
      break;
    }
    if (i >= n) throw InputError("schedule", 0, "end", "the last decision point must take `end`");
    if (a == Action::on) {
      if (j != i)
        throw InputError("schedule", 0, "on", "`on` at s_" + std::to_string(i) + "^" + std::to_string(j) +
                                                   " (localization must boot first)");
      LawPhase ph = phase(i + 1);
      ph.on_after_steps = 0;
      alive = run_law(ph);
      i = j = i + 1;
    } else if (a == Action::off) {
      alive = run_law(phase(i + 1));
      i = i + 1;
    } else if (a == Action::sbo) {
      const int m = setup.chain.sbo_target(i, setup.boot_steps);
      if (m < 0 || i == j)
        throw InputError("schedule", 0, "sbo", "`sbo` is not offered at s_" + std::to_string(i) + "^" + std::to_string(j));
      int boot_left = setup.boot_steps;
      for (int k = i + 1; k <= m && alive; ++k) {
        LawPhase ph = phase(k);
        ph.booting = true;
        if (k < m)
          boot_left -= ph.fixed_steps;
        else
          ph.on_after_steps = boot_left;
        alive = run_law(ph);
      }
      i = j = m;
    } else {
      throw InputError("schedule", 0, action_name(a), "not an action of a triangular MDP's decision state");
    }
    if (!alive) {
      out.collided = true;
      break;
    }
  }
  out.timeouts = static_cast<std::uint32_t>(timeouts);
  if (recorder) recorder->finish();
  return out;
}

}  // namespace tradeoff
