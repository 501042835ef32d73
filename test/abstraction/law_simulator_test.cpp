// The particle kernel's timing rules (docs/semantics.md, "One integration step" and "Sensor
// clocks") on hand-set sensor periods and law durations: when the first measurement of a law
// comes, how the clock carries across laws and restarts when a boot completes (also exactly at
// a law boundary), that the timeout counts from the law's start, and that a colliding step is
// counted. A trigger with loose thresholds fires at the first localization measurement, so a
// law's length in steps says when that measurement came; every expectation is counted by hand.
#include "abstraction/law_simulator.h"

#include <gtest/gtest.h>

#include <vector>

#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

using testing::scenario_yaml;

constexpr int kOdometrySteps = 4, kLocalizationSteps = 3;

// The fixture's robot at x~_0 with its own covariance, as a validation robot.
BeliefParticles one_robot(const SimulationSetup& setup, int clock) {
  BeliefParticles b;
  b.resize(setup.dynamics.dim(), 1);
  for (int d = 0; d < setup.dynamics.dim(); ++d) {
    b.x[d][0] = setup.chain.initial[static_cast<std::size_t>(d)];
    b.xh[d][0] = setup.chain.initial[static_cast<std::size_t>(d)];
  }
  b.P = Cov::Zero(setup.dynamics.dim(), setup.dynamics.dim());
  b.set_per_particle_covariance(b.P);
  b.nominal = setup.chain.initial;
  b.steps_since_measurement = clock;
  return b;
}

// Runs `phases` one after the other on one robot, as the builder and the validation run an
// action, and keeps what each law left.
struct Ran {
  ParticleLedger ledger;
  std::vector<std::uint32_t> law_steps;  // steps of each law
  std::vector<int> clock_after;          // the sensor clock after each law
  std::uint64_t timeouts = 0;
};

Ran run_phases(const LawSimulator& sim, BeliefParticles& b, const std::vector<LawPhase>& phases) {
  Ran r;
  r.ledger.reset(1);
  const RandomStream proc(StreamKey{5, 0, 0, 1}, StreamPurpose::process);
  const RandomStream meas(StreamKey{5, 0, 0, 1}, StreamPurpose::measurement);
  std::uint64_t counter = 0;
  std::vector<std::uint32_t> active = {0};
  for (const LawPhase& ph : phases) {
    if (active.empty()) break;
    const std::uint32_t before = r.ledger.steps_total[0];
    sim.run(b, ph, proc, meas, counter, active, r.ledger, &r.timeouts);
    r.law_steps.push_back(r.ledger.steps_total[0] - before);
    r.clock_after.push_back(b.steps_since_measurement);
  }
  return r;
}

class LawSimulatorTiming : public ::testing::Test {
 protected:
  LawSimulatorTiming()
      : sc_(load_scenario_text(scenario_yaml(), "fixture.yaml")),
        setup_(sc_),
        // Odometry every 4 steps, localization every 3; the trigger's thresholds are so loose
        // that it fires at the first localization measurement; the timeout is far away.
        sim_(setup_.dynamics, setup_.collision,
             SensorTiming{full_measurement(4, sc_.odometry.sigma, kOdometrySteps),
                          full_measurement(4, sc_.modules[0].sensor.sigma, kLocalizationSteps)}, 100.0,
             1e9, 1000) {}

  // Hand-set law durations and boot, as SimulationSetup's test does.
  std::vector<LawPhase> sbo(const std::vector<int>& law_steps, int boot_steps, int i = 0) {
    for (std::size_t k = 0; k < law_steps.size(); ++k) setup_.chain.laws.at(k).delta_steps = law_steps[k];
    setup_.boot_steps = boot_steps;
    return setup_.sbo_phases(i);
  }

  Scenario sc_;
  SimulationSetup setup_;
  LawSimulator sim_;
};

// Laws of 3 and 4 steps, a 5-step boot: law 1 boots throughout, law 2 boots for 2 more steps and
// is then on. Clock: law 1 steps 1-3 -> 1, 2, 3; law 2 step 1 -> 4 = odometry measurement (0);
// step 2, the last booting one -> 1; step 3, the boot has completed -> restart at 0, then 1;
// steps 4, 5 -> 2, 3 = the first localization measurement, and the trigger fires.
TEST_F(LawSimulatorTiming, LocalizationsFirstMeasurementComesOnePeriodAfterTheBoot) {
  const std::vector<LawPhase> phases = sbo({3, 4, 6}, 5);
  ASSERT_EQ(phases.size(), 2u);
  ASSERT_EQ(phases[1].on_after_steps, 2);
  BeliefParticles b = one_robot(setup_, 0);
  const Ran r = run_phases(sim_, b, phases);
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{3, 5}));
  EXPECT_EQ(r.clock_after, (std::vector<int>{3, 0}));
  EXPECT_EQ(r.ledger.steps_boot[0], 5u);  // exactly T_boot
  EXPECT_EQ(r.ledger.steps_on[0], 3u);    // one localization period
  EXPECT_EQ(r.timeouts, 0u);
}

// The boot ends exactly at a law boundary: laws of 3 and 2 steps last exactly the 5-step boot,
// so law 3 is on from its first step (sbo_phases: on_after_steps = 0). Clock: law 1 -> 1, 2, 3;
// law 2 -> 4 = odometry measurement (0), then 1; law 3: the boot has completed, restart at 0,
// then 1, 2, 3 = the first localization measurement at law 3's third step. (Carrying the
// odometry's clock of 1 into law 3 instead would measure at its second step.)
TEST_F(LawSimulatorTiming, BootEndingExactlyAtALawBoundaryRestartsTheClock) {
  const std::vector<LawPhase> phases = sbo({3, 2, 6}, 5);
  ASSERT_EQ(phases.size(), 3u);
  ASSERT_EQ(phases[2].on_after_steps, 0);
  ASSERT_TRUE(phases[2].booting);
  BeliefParticles b = one_robot(setup_, 0);
  const Ran r = run_phases(sim_, b, phases);
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{3, 2, 3}));
  EXPECT_EQ(r.clock_after, (std::vector<int>{3, 1, 0}));
  EXPECT_EQ(r.ledger.steps_boot[0], 5u);
  EXPECT_EQ(r.ledger.steps_on[0], 3u);
}

// The same boundary case as one boot inside a law of its own: with the boot ending one step into
// law 3 (laws 3 and 1 last 4 of the 5 steps) law 3 boots one step, restarts the clock at its
// second step and measures at its fourth; one localization period after the boot both times.
TEST_F(LawSimulatorTiming, BootEndingOneStepIntoALawRestartsTheClockThere) {
  const std::vector<LawPhase> phases = sbo({3, 1, 6}, 5);
  ASSERT_EQ(phases.size(), 3u);
  ASSERT_EQ(phases[2].on_after_steps, 1);
  BeliefParticles b = one_robot(setup_, 0);
  const Ran r = run_phases(sim_, b, phases);
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{3, 1, 4}));
  EXPECT_EQ(r.ledger.steps_boot[0], 5u);
  EXPECT_EQ(r.ledger.steps_on[0], 3u);
}

// An on-law (on from its start, not booting) keeps the clock it is handed: with 2 steps since
// the last measurement the first localization measurement is at its first step; with 0, at its
// third.
TEST_F(LawSimulatorTiming, OnLawKeepsTheClockItIsHanded) {
  for (const auto& [clock, steps] : {std::pair{2, 1u}, std::pair{0, 3u}, std::pair{1, 2u}}) {
    BeliefParticles b = one_robot(setup_, clock);
    const Ran r = run_phases(sim_, b, {setup_.on_phase(0)});
    EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{steps})) << "clock " << clock;
    EXPECT_EQ(r.ledger.steps_on[0], steps);
    EXPECT_EQ(r.ledger.steps_boot[0], 0u);
  }
}

// The clock carries across time-triggered laws: handed 6 steps since the last measurement (more
// than the odometry's period of 4, as after a localization period of 8), an off-law measures at
// its first step (clock 0), then counts 1, 2 over a 3-step law; the next 3-step law counts
// 3, 4 = measurement, 1.
TEST_F(LawSimulatorTiming, ClockCarriesAcrossTimeTriggeredLaws) {
  setup_.chain.laws.at(0).delta_steps = 3;
  setup_.chain.laws.at(1).delta_steps = 3;
  BeliefParticles b = one_robot(setup_, 6);
  const Ran r = run_phases(sim_, b, {setup_.law_phase(1), setup_.law_phase(2)});
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{3, 3}));
  EXPECT_EQ(r.clock_after, (std::vector<int>{2, 1}));
  EXPECT_EQ(r.ledger.steps_on[0], 0u);
  EXPECT_EQ(r.ledger.steps_boot[0], 0u);
}

// The timeout counts from the law's first step, booting steps included: a trigger that never
// fires (eps_mean below any reachable distance) and a 7-step timeout end the sbo's last law,
// booting for 2 steps, after 7 steps of which 5 are on; the robot does not collide and is not
// kept running (it goes on as localized).
TEST_F(LawSimulatorTiming, TimeoutCountsFromTheLawsStartIncludingItsBoot) {
  const LawSimulator never(setup_.dynamics, setup_.collision,
                           SensorTiming{full_measurement(4, sc_.odometry.sigma, kOdometrySteps),
                                        full_measurement(4, sc_.modules[0].sensor.sigma, kLocalizationSteps)},
                           1e-12, 1e9, 7);
  LawPhase last = setup_.law_phase(1);
  last.booting = true;
  last.on_after_steps = 2;
  BeliefParticles b = one_robot(setup_, 0);
  Ran r = run_phases(never, b, {last});
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{7}));
  EXPECT_EQ(r.ledger.steps_boot[0], 2u);
  EXPECT_EQ(r.ledger.steps_on[0], 5u);
  EXPECT_EQ(r.ledger.timeouts[0], 1u);
  EXPECT_EQ(r.timeouts, 1u);
  EXPECT_EQ(r.ledger.collided[0], 0u);

  BeliefParticles c = one_robot(setup_, 0);
  r = run_phases(never, c, {setup_.on_phase(0)});
  EXPECT_EQ(r.law_steps, (std::vector<std::uint32_t>{7}));
  EXPECT_EQ(r.ledger.steps_on[0], 7u);
  EXPECT_EQ(r.ledger.timeouts[0], 1u);
}

}  // namespace
}  // namespace tradeoff
