#include "abstraction/mdp_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "abstraction/belief_particles.h"
#include "abstraction/collision_map.h"
#include "abstraction/geometry.h"
#include "abstraction/kalman_filter.h"
#include "abstraction/law_simulator.h"
#include "abstraction/nominal_chain.h"
#include "abstraction/resampling.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "common/memory_budget.h"
#include "common/memory.h"
#include "common/one_line_text.h"
#include "common/progress.h"
#include "common/worker_threads.h"

namespace tradeoff {
namespace {

// Stream codes: the `action` part of a (seed, j, i, action) stream key.
enum StreamCode : std::uint32_t { kOn = 1, kOff = 2, kSbo = 3, kBelief = 5, kResample = 6, kChain = 7 };

// The extended filter's covariance depends on the state only for the unicycle and rover.
bool per_particle_covariance(const Scenario& sc) {
  return sc.covariance == CovarianceModel::per_particle && sc.model != RobotModel::linear2d;
}

class DiagonalBuilder {
 public:
  DiagonalBuilder(const Scenario& sc, const SimulationSetup& setup, std::uint64_t particles,
                  std::uint64_t seed)
      : sc_(sc), setup_(setup), n_particles_(particles), seed_(seed) {}

  // Builds every state s_i^{j,m} of diagonal (j, m) (one forward simulation from B~_j^m). Every
  // module's diagonal draws the same random numbers (common random numbers): the streams are
  // keyed by (j, i, action) alone, so that modules are compared on the same noise, and two
  // copies of one module build the same states.
  void build(int j, int m, TriangularMdp& mdp, std::atomic<std::uint64_t>& particle_steps,
             std::atomic<std::uint64_t>& timeouts, Progress* progress) const {
    const int n = sc_.waypoint_count();
    const std::size_t N = n_particles_;
    const int modules = setup_.modules();
    const bool on_chain = sc_.belief == BeliefModel::on_chain;
    // Column j needs B~_j and the chain's on-law from it (its own on-choice).
    if (on_chain) wait_for_chain(std::min(j + 2, n + 1));
    BeliefParticles b = on_chain ? chain_[static_cast<std::size_t>(m)][static_cast<std::size_t>(j)]
                                 : initial_belief(j, m);
    std::uint64_t reached = N;
    // The off-belief's surviving fraction since s_j^j: the product of the off-laws' k / N.
    double surviving = 1.0;
    bool beyond_window = false;
    ParticleLedger ledger;
    std::uint64_t steps = 0, timeouts_here = 0;
    for (int i = j; i <= n; ++i) {
      MdpState& st = mdp.state(mdp.decision_state(i, j, m));
      st.reached = reached;
      if (progress) progress->advance();
      if (beyond_window) {
        st.built = false;
        add_unreachable_choices(mdp, i, j, m);
        continue;
      }
      if (reached == 0) {
        add_unreachable_choices(mdp, i, j, m);
        continue;
      }
      if (i == n) {
        std::uint64_t in_target = 0;
        for (std::size_t p = 0; p < N; ++p)
          if (point_in_polygon(sc_.workspace.target, b.x[0][p], b.x[1][p])) ++in_target;
        st.choices.push_back(make_choice(Action::end, mdp.targ(), in_target, mdp.free(), nullptr, mdp));
        continue;
      }
      if (i == j) {  // on: law i+1 with localization on until its trigger
        // s_0^0 offers every module, s_i^{i,m} the one that is on.
        for (int k = i == 0 ? 0 : m; k < (i == 0 ? modules : m + 1); ++k) {
          // On the on-chain this law is the one the chain ran from B~_i, streams and all.
          // Its particles and their timeouts were counted there.
          if (on_chain) {
            ledger = chain_on_[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
          } else {
            BeliefParticles c = b;
            steps += run_on_law(c, i, k, ledger, timeouts_here);
          }
          st.choices.push_back(make_choice(Action::on, mdp.decision_state(i + 1, i + 1, k), survivors(ledger, N),
                                           mdp.coll(), &ledger, mdp, max_steps({setup_.on_phase(i, k)}), k));
        }
      }
      // The modules whose boot fits before the last law ends, each with its laws.
      std::vector<int> sbo_modules;
      std::vector<std::vector<LawPhase>> sbo_laws;
      bool any_sbo_from_start = false;
      for (int k = 0; k < modules; ++k)
        if (setup_.offers_sbo(i, j, k)) {
          sbo_modules.push_back(k);
          sbo_laws.push_back(setup_.sbo_phases(i, k));
          any_sbo_from_start = any_sbo_from_start || sbo_laws.back().size() == 1;
        }
      // While a module boots the robot drives exactly as under `off`, so when the boot outlasts
      // law i+1 the sbo goes on from the off-law's particles (common random numbers) instead of
      // simulating law i+1 twice; otherwise it starts from B~_i^j itself.
      BeliefParticles before_off;
      if (any_sbo_from_start) before_off = b;
      // off: law i+1 for Delta t_{i+1} with odometry only; the survivors become s_{i+1}^j.
      std::vector<std::uint32_t> active = all_slots(N);
      ledger.reset(N);
      std::uint64_t step_counter = 0;
      steps += setup_.simulator.run(b, setup_.law_phase(i + 1), stream(j, i, kOff, StreamPurpose::process),
                                    stream(j, i, kOff, StreamPurpose::measurement), step_counter, active,
                                    ledger, &timeouts_here);
      for (std::size_t s = 0; s < sbo_modules.size(); ++s) {  // sbo: odometry while booting, then on
        const int k = sbo_modules[s];
        const std::vector<LawPhase>& laws = sbo_laws[s];
        const bool continues_off = laws.size() > 1;
        BeliefParticles c = continues_off ? b : before_off;
        std::vector<std::uint32_t> sbo_active;
        ParticleLedger sbo_ledger;
        std::uint64_t sbo_counter = 0;
        std::size_t first = 0;
        if (continues_off) {
          sbo_active = active;
          sbo_ledger = ledger;
          sbo_ledger.steps_boot = sbo_ledger.steps_total;
          sbo_counter = step_counter;
          first = 1;
        } else {
          sbo_active = all_slots(N);
          sbo_ledger.reset(N);
        }
        const RandomStream proc = stream(j, i, kSbo, StreamPurpose::process);
        const RandomStream meas = stream(j, i, kSbo, StreamPurpose::measurement);
        const LawSimulator& sim = setup_.simulator_for(k);
        for (std::size_t l = first; l < laws.size() && !sbo_active.empty(); ++l)
          steps += sim.run(c, laws[l], proc, meas, sbo_counter, sbo_active, sbo_ledger, &timeouts_here);
        const int to = laws.back().law;
        st.choices.push_back(make_choice(Action::sbo, mdp.decision_state(to, to, k), survivors(sbo_ledger, N),
                                         mdp.coll(), &sbo_ledger, mdp, max_steps(laws), k));
      }
      {
        const std::uint64_t k = survivors(ledger, N);
        surviving *= static_cast<double>(k) / static_cast<double>(N);
        if (k > 0 && outside_window(i + 1 - j, surviving)) {
          // s_{i+1}^j is not built: its survivors go to coll, counted as pruned (the gap).
          Choice c = make_choice(Action::off, mdp.coll(), N, mdp.coll(), &ledger, mdp,
                                 max_steps({setup_.law_phase(i + 1)}));
          c.pruned = k;
          st.choices.push_back(std::move(c));
          beyond_window = true;
          reached = 0;
          continue;
        }
        st.choices.push_back(make_choice(Action::off, mdp.decision_state(i + 1, j, m), k, mdp.coll(),
                                         &ledger, mdp, max_steps({setup_.law_phase(i + 1)})));
        reached = k;
        if (k > 0) {
          // `active` holds exactly the survivors, in slot order.
          const double u = stream(j, i + 1, kResample, StreamPurpose::resample).uniform(0, 0);
          resample(b, active, N, u);
        }
      }
    }
    particle_steps += steps;
    timeouts += timeouts_here;
  }

  // B~_0 .. B~_n as the on-chain: B~_{i+1} is where the on-law from B~_i leaves its surviving
  // particles (true state, estimate, covariance), resampled to N: what a robot carries into
  // s_{i+1}^{i+1} after localization has converged, instead of the nominal estimate with N(0, Q)
  // around it. The on-law uses the on-action's own streams, so diagonal i's `on` choice is
  // exactly this simulation and reuses its ledger. Sequential in i; the columns run beside it,
  // each waiting only for the B~_j it starts from (wait_for_chain).
  // With several modules every module has its chain (B~_i^m), built side by side, law by law.
  void build_chain(std::atomic<std::uint64_t>& particle_steps, std::atomic<std::uint64_t>& timeouts) {
    const int n = sc_.waypoint_count();
    const std::size_t N = n_particles_;
    const auto modules = static_cast<std::size_t>(setup_.modules());
    chain_.assign(modules, std::vector<BeliefParticles>(static_cast<std::size_t>(n) + 1));
    chain_on_.assign(modules, std::vector<ParticleLedger>(static_cast<std::size_t>(n)));
    for (std::size_t m = 0; m < modules; ++m) chain_[m][0] = initial_belief(0, 0);
    publish_chain(1);
    std::uint64_t steps = 0, timeouts_here = 0;
    for (int i = 0; i < n; ++i) {
      for (std::size_t m = 0; m < modules; ++m) {
        const int module = static_cast<int>(m);
        BeliefParticles c = chain_[m][static_cast<std::size_t>(i)];
        ParticleLedger& ran = chain_on_[m][static_cast<std::size_t>(i)];
        steps += run_on_law(c, i, module, ran, timeouts_here);
        std::vector<std::uint32_t> alive;
        for (std::size_t p = 0; p < N; ++p)
          if (!ran.collided[p]) alive.push_back(static_cast<std::uint32_t>(p));
        if (alive.empty()) {  // nothing survives: fall back to the nominal belief
          chain_[m][static_cast<std::size_t>(i) + 1] = initial_belief(i + 1, module);
        } else {
          resample(c, alive, N, stream(i + 1, i + 1, kChain, StreamPurpose::resample).uniform(0, 0));
          const NominalLaw& law = setup_.chain_for(module).law(i + 1);
          c.P = law.q;
          c.nominal = law.belief_mean;
          c.steps_since_measurement = 0;  // the trigger fires on a measurement
          chain_[m][static_cast<std::size_t>(i) + 1] = std::move(c);
        }
      }
      publish_chain(i + 2);
    }
    particle_steps += steps;
    timeouts += timeouts_here;
  }

  // Releases every column waiting for the chain (it failed); they throw instead of waiting.
  void abandon_chain() {
    std::lock_guard<std::mutex> lock(chain_mutex_);
    chain_failed_ = true;
    chain_cv_.notify_all();
  }

 private:
  // Whether s_i^j with i - j = `offset` lies beyond the window, its off-belief having kept
  // `surviving` of the particles that left s_j^j.
  bool outside_window(int offset, double surviving) const {
    switch (sc_.window.mode) {
      case AbstractionWindow::Mode::full: return false;
      case AbstractionWindow::Mode::offset: return offset > sc_.window.max_offset;
      case AbstractionWindow::Mode::automatic: return surviving < sc_.window.epsilon;
    }
    return false;
  }

  // The `on` action at s_i^i: law i+1 on all N particles of `c` with localization on until its
  // trigger, on the streams of (j = i, i, on). Returns the particle-steps; `ledger` holds the rest.
  std::uint64_t run_on_law(BeliefParticles& c, int i, int module, ParticleLedger& ledger,
                           std::uint64_t& timeouts) const {
    std::vector<std::uint32_t> active = all_slots(n_particles_);
    ledger.reset(n_particles_);
    std::uint64_t step_counter = 0;
    return setup_.simulator_for(module).run(c, setup_.on_phase(i, module), stream(i, i, kOn, StreamPurpose::process),
                                stream(i, i, kOn, StreamPurpose::measurement), step_counter, active, ledger,
                                &timeouts);
  }

  RandomStream stream(int j, int i, std::uint32_t code, StreamPurpose purpose) const {
    return RandomStream(StreamKey{seed_, static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(i), code},
                        purpose);
  }

  static std::vector<std::uint32_t> all_slots(std::size_t n) {
    std::vector<std::uint32_t> v(n);
    for (std::size_t p = 0; p < n; ++p) v[p] = static_cast<std::uint32_t>(p);
    return v;
  }

  static std::uint64_t survivors(const ParticleLedger& ledger, std::size_t n) {
    std::uint64_t k = 0;
    for (std::size_t p = 0; p < n; ++p) k += ledger.collided[p] ? 0 : 1;
    return k;
  }

  // B~_j^m: the estimate is module m's nominal chain's, the true state is estimate + N(0, Q_j^m).
  BeliefParticles initial_belief(int j, int module) const {
    const std::size_t N = n_particles_;
    const int dim = setup_.dynamics.dim();
    BeliefParticles b;
    b.resize(dim, N);
    b.steps_since_measurement = 0;
    if (j == 0) {
      for (int d = 0; d < dim; ++d) {
        std::fill(b.x[d].begin(), b.x[d].end(), setup_.chain.initial[d]);
        std::fill(b.xh[d].begin(), b.xh[d].end(), setup_.chain.initial[d]);
      }
      b.P = Cov::Zero(dim, dim);
      if (per_particle_covariance(sc_)) b.set_per_particle_covariance(b.P);
      b.nominal = setup_.chain.initial;
      return b;
    }
    const NominalLaw& law = setup_.chain_for(module).law(j);
    b.P = law.q;
    if (per_particle_covariance(sc_)) b.set_per_particle_covariance(b.P);
    b.nominal = law.belief_mean;
    // A square root of Q_j that also works when Q_j is singular (zero noise).
    const Eigen::SelfAdjointEigenSolver<Cov> es(law.q);
    const Cov L = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    const RandomStream rs = stream(j, j, kBelief, StreamPurpose::belief);
    double xi[kMaxStateDim];
    for (std::size_t p = 0; p < N; ++p) {
      rs.normal4(p, 0, xi);
      for (int d = 0; d < dim; ++d) {
        double e = 0.0;
        for (int c = 0; c < dim; ++c) e += L(d, c) * xi[c];
        b.x[d][p] = law.belief_mean[d] + e;
        b.xh[d][p] = law.belief_mean[d];
      }
    }
    return b;
  }

  // The expectation over the N particles of what each accrued (eq. (mdpCost), refined so that a
  // collided robot stops consuming at its collision).
  // The most integration steps one particle can spend in these laws: a time-triggered law's fixed
  // steps, a triggered one's timeout. Bounds every reward of the choice (the range the robust
  // guarantees assume, docs/uncertainty.md).
  std::uint64_t max_steps(const std::vector<LawPhase>& phases) const {
    std::uint64_t steps = 0;
    for (const LawPhase& p : phases)
      steps += static_cast<std::uint64_t>(p.on_after_steps >= 0 ? setup_.simulator.timeout_steps() : p.fixed_steps);
    return steps;
  }

  // `module`: the module an on or sbo switches on (its boot and on-power are the bracket).
  Choice make_choice(Action a, StateId to, std::uint64_t k, StateId rest, const ParticleLedger* ledger,
                     const TriangularMdp& mdp, std::uint64_t choice_max_steps = 0, int module = 0) const {
    const std::uint64_t N = n_particles_;
    const LocalizationModule& lm = sc_.module(module);
    Choice c;
    c.action = a;
    c.module = a == Action::on || a == Action::sbo ? module : 0;
    auto add = [&](StateId s, std::uint64_t count) {
      if (count > 0)
        c.transitions.push_back(Transition{s, count, static_cast<double>(count) / static_cast<double>(N)});
    };
    if (to < rest) {
      add(to, k);
      add(rest, N - k);
    } else {
      add(rest, N - k);
      add(to, k);
    }
    (void)mdp;
    if (ledger) {
      const double dt = sc_.dt_s;
      const double boot_w = lm.boot_energy_j / lm.boot_time_s;
      std::uint64_t total = 0, boot = 0, on = 0;
      for (std::size_t p = 0; p < N; ++p) {
        total += ledger->steps_total[p];
        boot += ledger->steps_boot[p];
        on += ledger->steps_on[p];
      }
      const double inv_n = 1.0 / static_cast<double>(N);
      c.duration_s = dt * static_cast<double>(total) * inv_n;
      c.energy_loc_j = dt * (boot_w * static_cast<double>(boot) +
                             lm.on_power_w * static_cast<double>(on)) * inv_n;
      c.energy_j = sc_.base_power_w * c.duration_s + c.energy_loc_j;
      c.spread = reward_spread(*ledger, to < rest, to == rest, lm);
      const double most_s = dt * static_cast<double>(choice_max_steps);
      // Under `off` the module draws nothing; otherwise at most its higher power throughout.
      const double loc_w = a == Action::off ? 0.0 : std::max(boot_w, lm.on_power_w);
      c.spread->range = {most_s * (sc_.base_power_w + loc_w), most_s * loc_w, most_s};
    }
    return c;
  }

  // Per outcome (collided or not), the mean of each reward over its particles, and the spread
  // around those means: what the error bars of a prediction need (docs/uncertainty.md).
  // `one_outcome`: every particle went to the same state (a pruned off choice: all to coll).
  RewardSpread reward_spread(const ParticleLedger& ledger, bool survivors_first, bool one_outcome,
                             const LocalizationModule& lm) const {
    const std::size_t N = n_particles_;
    const double dt = sc_.dt_s;
    const double boot_w = lm.boot_energy_j / lm.boot_time_s;
    const double on_w = lm.on_power_w;
    auto rewards = [&](std::size_t p) {
      const double duration = dt * static_cast<double>(ledger.steps_total[p]);
      const double loc = dt * (boot_w * static_cast<double>(ledger.steps_boot[p]) +
                               on_w * static_cast<double>(ledger.steps_on[p]));
      return std::array<double, 3>{sc_.base_power_w * duration + loc, loc, duration};
    };
    // Group 0 collided, group 1 survived.
    std::array<std::array<double, 3>, 2> sum{};
    std::array<std::uint64_t, 2> count{};
    for (std::size_t p = 0; p < N; ++p) {
      const int g = ledger.collided[p] || one_outcome ? 0 : 1;
      const std::array<double, 3> r = rewards(p);
      ++count[g];
      for (int k = 0; k < 3; ++k) sum[g][k] += r[k];
    }
    std::array<std::array<double, 3>, 2> mean{};
    for (int g = 0; g < 2; ++g)
      for (int k = 0; k < 3; ++k) mean[g][k] = count[g] > 0 ? sum[g][k] / static_cast<double>(count[g]) : 0.0;
    std::array<double, 3> ss{};
    for (std::size_t p = 0; p < N; ++p) {
      const int g = ledger.collided[p] || one_outcome ? 0 : 1;
      const std::array<double, 3> r = rewards(p);
      for (int k = 0; k < 3; ++k) ss[k] += (r[k] - mean[g][k]) * (r[k] - mean[g][k]);
    }
    RewardSpread spread;
    for (int k = 0; k < 3; ++k) spread.within_sd[k] = std::sqrt(ss[k] / static_cast<double>(N));
    // In the order of c.transitions (sorted by target; groups without particles have none).
    const int order[2] = {survivors_first ? 1 : 0, survivors_first ? 0 : 1};
    for (int g : order)
      if (count[g] > 0) spread.outcome_mean.push_back(mean[g]);
    return spread;
  }

  // The choices of s_i^{j,m} in the order build() offers them, all to coll at cost 0.
  void add_unreachable_choices(TriangularMdp& mdp, int i, int j, int m) const {
    MdpState& st = mdp.state(mdp.decision_state(i, j, m));
    const std::uint64_t N = n_particles_;
    auto to_coll = [&](Action a, int module) {
      Choice c{a, {Transition{mdp.coll(), N, 1.0}}};
      c.module = module;
      st.choices.push_back(std::move(c));
    };
    const int n = sc_.waypoint_count(), modules = setup_.modules();
    if (i == n) {
      to_coll(Action::end, 0);
      return;
    }
    if (i == j)
      for (int k = i == 0 ? 0 : m; k < (i == 0 ? modules : m + 1); ++k) to_coll(Action::on, k);
    for (int k = 0; k < modules; ++k)
      if (setup_.offers_sbo(i, j, k)) to_coll(Action::sbo, k);
    to_coll(Action::off, 0);
  }

  void publish_chain(int ready) {
    std::lock_guard<std::mutex> lock(chain_mutex_);
    chain_ready_ = ready;
    chain_cv_.notify_all();
  }

  // Blocks until B~_0 .. B~_{count-1} (and the on-laws between them) are built.
  void wait_for_chain(int count) const {
    std::unique_lock<std::mutex> lock(chain_mutex_);
    chain_cv_.wait(lock, [&] { return chain_ready_ >= count || chain_failed_; });
    if (chain_ready_ < count) throw std::runtime_error("abstraction: the on-chain was not built");
  }

  const Scenario& sc_;
  const SimulationSetup& setup_;
  std::uint64_t n_particles_;
  std::uint64_t seed_;
  // chain_[m][j]: B~_j^m from module m's on-chain (belief: on-chain only); chain_on_[m][i]: the
  // on-law from B~_i^m to B~_{i+1}^m, what the on:m choice of s_i^{i,m} accrued.
  std::vector<std::vector<BeliefParticles>> chain_;
  std::vector<std::vector<ParticleLedger>> chain_on_;
  mutable std::mutex chain_mutex_;
  mutable std::condition_variable chain_cv_;
  int chain_ready_ = 0;  // B~_0 .. B~_{chain_ready_-1} are built
  bool chain_failed_ = false;
};

}  // namespace

std::size_t default_memory_cap_bytes() { return physical_memory_bytes() / 2; }

std::vector<MemoryPart> build_memory_parts(const Scenario& sc, std::uint64_t particles, unsigned threads,
                                           bool particles_from_command_line) {
  const int n = sc.waypoint_count();
  const std::size_t belief = BeliefParticles::bytes_for(sc.state_dim(), 1, per_particle_covariance(sc));
  const std::size_t per_particle = 3 * belief + 4 * 3 + 1 + 4;
  const auto nn = static_cast<std::size_t>(n), modules = static_cast<std::size_t>(sc.module_count());
  const std::size_t states = (nn + 1) + modules * nn * (nn + 1) / 2 + 3;
  // The on-chain keeps B~_0 .. B~_n and the ledgers of the n on-laws between them for the whole
  // build, per module.
  const std::size_t ledger = 4 * 4 + 1;
  const std::size_t chain =
      sc.belief == BeliefModel::on_chain ? modules * ((nn + 1) * belief + nn * ledger) : 0;
  const std::string particle_source = particles_from_command_line ? "command line" : sc.source_path;
  const std::string particle_field = particles_from_command_line ? "--particles" : "abstraction.particles";
  const std::string N = std::to_string(particles), W = std::to_string(n);
  std::vector<MemoryPart> parts;
  parts.push_back({N + " particles per belief x " + std::to_string(threads) + " threads",
                   static_cast<std::size_t>(threads) * per_particle * particles, particle_source, particle_field,
                   "fewer particles or --threads"});
  // Per state: its choices in the MDP and, the larger part, the JSON tree write_mdp_json builds
  // (measured: 540 MB resident for warehouse-patrol's 45,454 states at 10^4 particles, 564 MB
  // for its whole run; the estimate is 557 MiB). The triangle grows as the waypoints squared.
  parts.push_back({"the " + std::to_string(states) + " states of " + W + " waypoints", states * 2000, sc.source_path,
                   "trajectory.waypoints", "fewer waypoints (a mission split in parts)"});
  if (chain > 0)
    parts.push_back({"the on-chain beliefs (" + W + " waypoints x " + N + " particles)", chain * particles,
                     particle_source, particle_field, "fewer particles or waypoints"});
  return parts;
}

std::size_t estimate_build_memory_bytes(const Scenario& sc, std::uint64_t particles, unsigned threads) {
  return total_bytes(build_memory_parts(sc, particles, threads, false));
}

AbstractionWindow parse_window(const std::string& text) {
  AbstractionWindow w;
  w.epsilon = std::numeric_limits<double>::quiet_NaN();  // unset: resolve_window takes the scenario's
  if (text == "full") return w;
  if (text == "auto") {
    w.mode = AbstractionWindow::Mode::automatic;
    return w;
  }
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(text) < 1 || std::stoi(text) > 100000)
    throw InputError("command line", 0, "--window",
                     "expected full, auto or an integer K in 1..100000 (build s_i^j for i - j <= K); got '" +
                         one_line_text(text) + "'");
  w.mode = AbstractionWindow::Mode::offset;
  w.max_offset = std::stoi(text);
  return w;
}

AbstractionWindow resolve_window(const Scenario& sc, const BuildOptions& options) {
  AbstractionWindow w = sc.window;
  if (options.window) {
    const double scenario_epsilon = w.epsilon;
    w = *options.window;
    if (std::isnan(w.epsilon)) w.epsilon = scenario_epsilon;  // --window auto keeps the scenario's epsilon
  }
  if (options.window_epsilon) {
    if (w.mode != AbstractionWindow::Mode::automatic)
      throw InputError("command line", 0, "--window-epsilon",
                       "is used only with an automatic window; expected --window auto or a scenario with window: auto");
    if (!(*options.window_epsilon > 0 && *options.window_epsilon < 1))
      throw InputError("command line", 0, "--window-epsilon", "expected a number in (0, 1)");
    w.epsilon = *options.window_epsilon;
  }
  return w;
}

void check_build_memory(const Scenario& sc, const BuildOptions& options) {
  (void)resolve_window(sc, options);
  const std::uint64_t N = options.particles > 0 ? options.particles : sc.particles;
  const unsigned threads = std::max(1u, options.threads);
  const bool from_command_line = options.particles > 0;
  if (N > 0xffffffffull)
    throw InputError(from_command_line ? "command line" : sc.source_path, 0,
                     from_command_line ? "--particles" : "abstraction.particles",
                     "expected at most 4294967295 particles, got " + std::to_string(N));
  const std::size_t cap = options.max_memory_bytes > 0 ? options.max_memory_bytes : default_memory_cap_bytes();
  check_memory_budget(build_memory_parts(sc, N, threads, from_command_line), cap);
}

TriangularMdp build_mdp(const Scenario& scenario, const BuildOptions& options, BuildStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  Scenario sc = scenario;
  sc.window = resolve_window(scenario, options);
  const std::uint64_t N = options.particles > 0 ? options.particles : sc.particles;
  const std::uint64_t seed = options.seed_set ? options.seed : sc.seed;
  const unsigned threads = std::max(1u, options.threads);
  check_build_memory(sc, options);

  const SimulationSetup setup(sc);
  const int n = sc.waypoint_count();
  TriangularMdp mdp(n, N, sc.mdp_module_names());
  MdpProvenance& prov = mdp.provenance();
  prov.scenario_name = sc.name;
  prov.scenario_hash = sc.source_hash;
  prov.seed = seed;
  prov.tool_version = TRADEOFF_VERSION;
  for (const NominalLaw& law : setup.chain.laws) prov.law_duration_s.push_back(law.delta_steps * sc.dt_s);

  DiagonalBuilder builder(sc, setup, N, seed);
  // Diagonal t: (j, m) = (0, 0) for t = 0, else (1 + (t-1) / K, (t-1) % K); with one module t = j.
  const int modules = sc.module_count(), diagonals = 1 + n * modules;
  std::atomic<int> next{0};
  std::atomic<std::uint64_t> particle_steps{0}, timeouts{0};
  const std::size_t decision_states = mdp.state_count() - 3;
  Progress::set_enabled(options.show_progress);
  Progress progress("abstraction: states built", decision_states, "states");
  std::mutex error_mutex;
  std::exception_ptr error;
  const bool on_chain = sc.belief == BeliefModel::on_chain;
  auto worker = [&](bool builds_chain) {
    try {
      // The first worker builds the on-chain, then takes columns like the others.
      if (builds_chain) builder.build_chain(particle_steps, timeouts);
      for (int t; (t = next.fetch_add(1)) < diagonals;)
        builder.build(t == 0 ? 0 : 1 + (t - 1) / modules, t == 0 ? 0 : (t - 1) % modules, mdp, particle_steps,
                      timeouts, &progress);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = diagonals;
      if (on_chain) builder.abandon_chain();
    }
  };
  run_worker_threads(
      threads, [&](unsigned t) { worker(t == 0 && on_chain); },
      [&] {
        next = diagonals;
        if (on_chain) builder.abandon_chain();
      });
  if (error) std::rethrow_exception(error);
  prov.timeouts = timeouts;
  for (const MdpState& st : mdp.states())
    if (!st.built) {
      prov.window = window_text(sc.window);
      if (sc.window.mode == AbstractionWindow::Mode::automatic) prov.window_epsilon = sc.window.epsilon;
      break;
    }

  if (stats) {
    stats->build_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->particle_steps = particle_steps;
  }
  const std::string problem = mdp.check();
  if (!problem.empty()) throw std::logic_error("abstraction produced an invalid MDP: " + problem);
  return mdp;
}

}  // namespace tradeoff
