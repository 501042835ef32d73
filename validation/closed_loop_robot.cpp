#include "validation/closed_loop_robot.h"

#include <optional>
#include <string>

#include "abstraction/kalman_filter.h"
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
  void on_step(double x_m, double y_m, bool localization_on, bool booting) {
    ++step_;
    last_ = {static_cast<double>(step_) * dt_s_, x_m, y_m,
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

// One robot's continuous state: true state, its own estimate and covariance, sensor clock.
struct RobotState {
  double x[kMaxStateDim] = {0, 0, 0, 0};
  double xh[kMaxStateDim] = {0, 0, 0, 0};
  Cov P;
  int steps_since_measurement = 0;
};

// One law of the closed loop for a single robot: the same step as the abstraction's
// LawSimulator (true dynamics with process noise, the estimate's prediction, the covariance
// predict/update, measurements at the active sensor's rate, the trigger of eq. (termrule) once
// localization is on, the timeout), except that the extended filter is linearized at this
// robot's own estimate. Written out here, scalar, so that a run can be recorded step by step
// and one robot does not pay for the particle kernel's vector lanes. Returns false on collision.
class RobotLoop {
 public:
  RobotLoop(const Scenario& sc, const SimulationSetup& setup)
      : dyn_(setup.dynamics),
        coll_(setup.collision),
        sensors_(setup.sensors),
        qd_(setup.dynamics.process_covariance()),
        noise_(setup.dynamics.process_noise_scale()),
        eps2_(sc.controller.eps_mean_m * sc.controller.eps_mean_m),
        eps_var_(sc.controller.eps_var),
        timeout_steps_(setup.simulator.timeout_steps()) {}

  bool run(RobotState& s, const LawPhase& ph, const RandomStream& proc, const RandomStream& meas,
           std::uint64_t& step_counter, RobotOutcome& out, TraceRecorder* rec) const {
    const int n = dyn_.dim();
    const bool triggered = ph.on_after_steps >= 0;
    double u[kMaxStateDim], xi[kMaxStateDim];
    for (int t = 0;; ++t) {
      if (!triggered && t >= ph.fixed_steps) return true;
      if (triggered && t >= timeout_steps_) {
        ++out.timeouts;
        return true;
      }
      const bool loc_on = triggered && t >= ph.on_after_steps;
      // The localization's first measurement comes one full period after it switches on.
      if (triggered && t == ph.on_after_steps && t > 0) s.steps_since_measurement = 0;
      const std::uint32_t step = static_cast<std::uint32_t>(step_counter++);

      covariance_predict(s.P, dyn_.transition_jacobian(s.xh), qd_);
      dyn_.control(s.xh, ph.wx, ph.wy, u);
      proc.normal4(0, step, xi);
      dyn_.step(s.x, u, xi, noise_);
      dyn_.predict(s.xh, u);
      ++out.steps_total;
      if (loc_on)
        ++out.steps_on;
      else if (ph.booting)
        ++out.steps_boot;
      const bool collided = coll_.collides(s.x[0], s.x[1]);
      if (rec) rec->on_step(s.x[0], s.x[1], loc_on, ph.booting);
      if (collided) return false;

      const int period = loc_on ? sensors_.localization_steps : sensors_.odometry_steps;
      if (++s.steps_since_measurement < period) continue;
      s.steps_since_measurement = 0;
      const double sigma = loc_on ? sensors_.sigma_localization : sensors_.sigma_odometry;
      const Cov K = covariance_update(s.P, sigma);
      meas.normal4(0, step, xi);
      double innov[kMaxStateDim];
      for (int d = 0; d < n; ++d) innov[d] = s.x[d] + sigma * xi[d] - s.xh[d];
      for (int r = 0; r < n; ++r) {
        double corr = 0.0;
        for (int c = 0; c < n; ++c) corr += K(r, c) * innov[c];
        s.xh[r] += corr;
      }
      if (loc_on && ph.q_target && (s.P - *ph.q_target).cwiseAbs().maxCoeff() < eps_var_) {
        const double ex = s.xh[0] - ph.wx, ey = s.xh[1] - ph.wy;
        if (ex * ex + ey * ey < eps2_) return true;
      }
    }
  }

 private:
  const RobotDynamics& dyn_;
  const CollisionMap& coll_;
  SensorTiming sensors_;
  Cov qd_;
  double noise_, eps2_, eps_var_;
  int timeout_steps_;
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
  RobotState st;
  for (int d = 0; d < dim; ++d) st.x[d] = st.xh[d] = setup.chain.initial[d];
  st.P = Cov::Zero(dim, dim);

  std::optional<TraceRecorder> recorder;
  if (trace) {
    trace->clear();
    trace->push_back({0.0, st.x[0], st.x[1], LocalizationStatus::on});
    recorder.emplace(*trace, decimation, sc.dt_s);
  }

  const RobotLoop loop(sc, setup);
  RobotOutcome out;
  std::uint64_t step_counter = 0;  // one clock for the whole run keys the noise streams
  auto phase = [&](int law) {
    LawPhase ph;
    ph.law = law;
    const Point2 w = sc.waypoints[static_cast<std::size_t>(law - 1)];
    ph.wx = w.x_m;
    ph.wy = w.y_m;
    ph.fixed_steps = setup.chain.law(law).delta_steps;
    ph.q_target = &setup.chain.law(law).q;
    return ph;
  };
  auto run_law = [&](const LawPhase& ph) {
    return loop.run(st, ph, proc, meas, step_counter, out, recorder ? &*recorder : nullptr);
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
      out.reached_target = point_in_polygon(sc.workspace.target, st.x[0], st.x[1]);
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
  if (recorder) recorder->finish();
  return out;
}

}  // namespace tradeoff
