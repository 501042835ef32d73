// LawSimulator: executes one control law of the trajectory on a set of particles (the closed
// loop of true dynamics, sensors, Kalman filter and controller), with the termination rule of
// eq. (termrule): time-triggered while localization is not on, convergence-triggered once it is.
// Used by the MDP builder (N particles at once) and by the closed-loop validation (a block of
// robots at the same decision state taking the same action).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "abstraction/belief_particles.h"
#include "abstraction/collision_map.h"
#include "abstraction/kernel_isa.h"
#include "abstraction/measurement_model.h"
#include "abstraction/random_stream.h"
#include "abstraction/robot_dynamics.h"

namespace tradeoff {

// What the localization module does during one law.
struct LawPhase {
  int law = 1;                 // i: drives toward waypoint x~_i
  double wx = 0.0, wy = 0.0;   // x~_i
  // Time trigger: the law ends after exactly this many steps (used when localization is not on
  // at any point of the law). Ignored when on_after_steps >= 0.
  int fixed_steps = 0;
  // Localization is on from this step of the law on (0: from the start; k > 0: booting ends
  // after k steps); -1: not on during this law. When >= 0 the law ends by its trigger.
  int on_after_steps = -1;
  // The steps before on_after_steps (or all steps) are booting. With on_after_steps = 0 the
  // boot completed exactly at the law's start: no step is booting, but the sensor clock restarts.
  bool booting = false;
  const Cov* q_target = nullptr;  // Q_i, for the trigger's covariance condition
};

// Per-particle bookkeeping over one action (one or more laws); indices are particle slots.
struct ParticleLedger {
  std::vector<std::uint32_t> steps_total, steps_boot, steps_on;
  std::vector<std::uint32_t> timeouts;  // laws that ended at the timeout instead of the trigger
  std::vector<std::uint8_t> collided;
  void reset(std::size_t n) {
    steps_total.assign(n, 0);
    steps_boot.assign(n, 0);
    steps_on.assign(n, 0);
    timeouts.assign(n, 0);
    collided.assign(n, 0);
  }
};

// Sees every running particle after each integration step, before the collision check (the
// validation records its sample runs with it). The abstraction runs without one.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(std::uint32_t slot, double x_m, double y_m, bool localization_on, bool booting) = 0;
};

// The robot's two sensors as the filter sees them: odometry while localization is not on,
// localization while it is (what each measures, its noise, its period in steps).
struct SensorTiming {
  MeasurementModel odometry, localization;
};

// The nominal state after each step of one law, shared by the law's tiles: every tile starts from
// the same nominal and steps it alike, so the first tile's sequence serves the others (a scalar
// cos and sin per step, which a tile of a few lanes would otherwise pay in full).
struct NominalPath {
  std::vector<std::array<double, kMaxStateDim>> after_step;  // after_step[t]: after t + 1 steps
};

class LawSimulator {
 public:
  LawSimulator(const RobotDynamics& dynamics, const CollisionMap& collision, SensorTiming sensors,
               double eps_mean_m, double eps_var, int timeout_steps);

  // Runs one law for the particles listed in `active` (slot indices into `b`), advancing
  // `step_counter` (the action's step index, which keys the random streams). On return `active`
  // holds the particles still running (empty after a convergence-triggered law) and `ledger`
  // has the steps each particle spent. The filter covariance is the belief's: per particle when
  // `b` carries one per particle (linearized at each particle's own estimate), else shared.
  // Returns the number of particle-steps simulated.
  std::uint64_t run(BeliefParticles& b, const LawPhase& phase, const RandomStream& process_noise,
                    const RandomStream& measurement_noise, std::uint64_t& step_counter,
                    std::vector<std::uint32_t>& active, ParticleLedger& ledger,
                    std::uint64_t* timeouts, StepObserver* observer = nullptr) const;

  const RobotDynamics& dynamics() const { return dyn_; }
  const CollisionMap& collision() const { return coll_; }
  const SensorTiming& sensors() const { return sensors_; }
  int timeout_steps() const { return timeout_steps_; }
  double eps_mean_m() const { return eps_mean_m_; }
  double eps_var() const { return eps_var_; }
  // The instruction set the kernel runs with: selected_kernel_isa() when constructed. Every
  // instruction set gives the same results (test/abstraction/kernel_isa_test.cpp).
  KernelIsa kernel_isa() const { return isa_; }

 private:
  // run() for at most kTileParticles particles, by the kernel built for isa_.
  std::uint64_t run_tile(BeliefParticles& b, const LawPhase& phase, const RandomStream& process_noise,
                         const RandomStream& measurement_noise, std::uint64_t& step_counter,
                         std::vector<std::uint32_t>& active, ParticleLedger& ledger, std::uint64_t* timeouts,
                         StepObserver* observer, NominalPath& nominal_path) const;

  const RobotDynamics& dyn_;
  const CollisionMap& coll_;
  SensorTiming sensors_;
  double eps_mean_m_, eps_var_;
  int timeout_steps_;
  KernelIsa isa_;
};

}  // namespace tradeoff
