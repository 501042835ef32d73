// The particle kernel's instruction sets: the choice follows TRADEOFF_KERNEL_ISA and refuses what
// this binary or CPU cannot run, and every instruction set available here gives the same
// particles, bit for bit, and the same MDP (a user's results do not depend on the CPU).
#include "abstraction/kernel_isa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "abstraction/law_simulator.h"
#include "abstraction/mdp_builder.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// Sets TRADEOFF_KERNEL_ISA for one scope (the tests run before any worker thread starts).
class KernelIsaVariable {
 public:
  explicit KernelIsaVariable(const std::string& value) { setenv("TRADEOFF_KERNEL_ISA", value.c_str(), 1); }
  ~KernelIsaVariable() { unsetenv("TRADEOFF_KERNEL_ISA"); }
};

TEST(KernelIsa, UnsetOrAutoSelectsTheBestAvailable) {
  const std::vector<KernelIsa> available = available_kernel_isas();
  ASSERT_FALSE(available.empty());
  EXPECT_EQ(available.front(), KernelIsa::generic);
  unsetenv("TRADEOFF_KERNEL_ISA");
  EXPECT_EQ(selected_kernel_isa(), available.back());
  KernelIsaVariable v("auto");
  EXPECT_EQ(selected_kernel_isa(), available.back());
}

TEST(KernelIsa, TheVariableNamesTheInstructionSet) {
  for (KernelIsa isa : available_kernel_isas()) {
    KernelIsaVariable v(kernel_isa_name(isa));
    EXPECT_EQ(selected_kernel_isa(), isa);
  }
}

TEST(KernelIsa, AnUnknownOrUnavailableNameIsRefusedNamingTheVariable) {
  {
    KernelIsaVariable v("sse9");
    try {
      selected_kernel_isa();
      FAIL() << "accepted sse9";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "TRADEOFF_KERNEL_ISA");
      EXPECT_NE(std::string(e.what()).find("sse9"), std::string::npos) << e.what();
    }
  }
  for (KernelIsa isa : {KernelIsa::avx2, KernelIsa::avx512}) {
    if (kernel_isa_available(isa)) continue;
    KernelIsaVariable v(kernel_isa_name(isa));
    EXPECT_THROW(selected_kernel_isa(), InputError) << kernel_isa_name(isa);
  }
}

// Everything the kernel leaves in a belief and a ledger after an action.
struct KernelResult {
  std::vector<std::vector<double>> x, xh, p;
  std::vector<std::uint32_t> steps_total, steps_on;
  std::vector<std::uint8_t> collided;
  std::uint64_t particle_steps = 0;
  bool operator==(const KernelResult&) const = default;
};

// 2,000 particles from x~_0 through law 1 with odometry and law 2 with localization on until the
// trigger (tiles of the kernel, compaction, both sensors and the trigger all take part).
KernelResult run_kernel(const std::string& scenario, KernelIsa isa, bool per_particle_covariance) {
  KernelIsaVariable v(kernel_isa_name(isa));
  const Scenario sc = load_scenario(scenario_path(scenario));
  const SimulationSetup setup(sc);
  EXPECT_EQ(setup.simulator.kernel_isa(), isa);
  const int dim = setup.dynamics.dim();
  constexpr std::size_t n = 2000;
  BeliefParticles b;
  b.resize(dim, n);
  for (int d = 0; d < dim; ++d) {
    std::fill(b.x[d].begin(), b.x[d].end(), setup.chain.initial[static_cast<std::size_t>(d)]);
    std::fill(b.xh[d].begin(), b.xh[d].end(), setup.chain.initial[static_cast<std::size_t>(d)]);
  }
  b.P = Cov::Zero(dim, dim);
  if (per_particle_covariance) b.set_per_particle_covariance(b.P);
  b.nominal = setup.chain.initial;
  std::vector<std::uint32_t> active(n);
  for (std::size_t p = 0; p < n; ++p) active[p] = static_cast<std::uint32_t>(p);
  ParticleLedger ledger;
  ledger.reset(n);
  const RandomStream proc(StreamKey{7, 0, 0, 2}, StreamPurpose::process);
  const RandomStream meas(StreamKey{7, 0, 0, 2}, StreamPurpose::measurement);
  std::uint64_t counter = 0;
  KernelResult r;
  r.particle_steps += setup.simulator.run(b, setup.law_phase(1), proc, meas, counter, active, ledger, nullptr);
  r.particle_steps += setup.simulator.run(b, setup.on_phase(1), proc, meas, counter, active, ledger, nullptr);
  r.x.assign(b.x.begin(), b.x.begin() + dim);
  r.xh.assign(b.xh.begin(), b.xh.begin() + dim);
  if (per_particle_covariance) r.p.assign(b.p.begin(), b.p.end());
  r.steps_total = ledger.steps_total;
  r.steps_on = ledger.steps_on;
  r.collided = ledger.collided;
  return r;
}

// The kernels built with FMA (AVX2, AVX-512) contract the same expressions and call libmvec's
// cos and log, whose variants agree: their particles are identical bit for bit. The baseline
// build has no FMA, so its particles may differ in the last bits; its MDP is compared below.
TEST(KernelIsa, FmaInstructionSetsGiveTheSameParticlesBitForBit) {
  std::vector<KernelIsa> fma;
  for (KernelIsa isa : available_kernel_isas())
    if (isa != KernelIsa::generic) fma.push_back(isa);
  if (fma.size() < 2) GTEST_SKIP() << "fewer than two FMA instruction sets run on this CPU";
  for (const std::string scenario : {"tiny", "rover", "hardware-ipc"})
    for (bool own : {true, false}) {
      const KernelResult first = run_kernel(scenario, fma.front(), own);
      EXPECT_GT(first.particle_steps, 0u);
      for (std::size_t k = 1; k < fma.size(); ++k)
        EXPECT_TRUE(run_kernel(scenario, fma[k], own) == first)
            << scenario << (own ? " (own covariance)" : " (shared covariance)") << ": "
            << kernel_isa_name(fma[k]) << " differs from " << kernel_isa_name(fma.front());
    }
}

std::string mdp_text(const std::string& scenario, KernelIsa isa) {
  KernelIsaVariable v(kernel_isa_name(isa));
  BuildOptions o;
  o.particles = 500;
  o.threads = 1;
  o.show_progress = false;
  std::ostringstream out;
  write_mdp_json(build_mdp(load_scenario(scenario_path(scenario)), o), out);
  return out.str();
}

// What a user sees: `tradeoff abstract` writes the same mdp.json with either FMA build.
TEST(KernelIsa, FmaInstructionSetsGiveTheSameMdp) {
  std::vector<KernelIsa> fma;
  for (KernelIsa isa : available_kernel_isas())
    if (isa != KernelIsa::generic) fma.push_back(isa);
  if (fma.size() < 2) GTEST_SKIP() << "fewer than two FMA instruction sets run on this CPU";
  const std::string first = mdp_text("tiny", fma.front());
  for (std::size_t k = 1; k < fma.size(); ++k) EXPECT_EQ(mdp_text("tiny", fma[k]), first) << kernel_isa_name(fma[k]);
}

// The baseline build (no FMA, libmvec) is not bit-identical to the FMA builds, but it simulates
// the same robot: its MDP's probabilities agree with theirs within sampling error.
TEST(KernelIsa, TheBaselineBuildAgreesWithinSamplingError) {
  const std::vector<KernelIsa> available = available_kernel_isas();
  if (available.size() < 2) GTEST_SKIP() << "only the baseline kernel runs on this CPU";
  BuildOptions o;
  o.particles = 2000;
  o.threads = 2;
  o.show_progress = false;
  const Scenario sc = load_scenario(scenario_path("tiny"));
  auto build_with = [&](KernelIsa isa) {
    KernelIsaVariable v(kernel_isa_name(isa));
    return build_mdp(sc, o);
  };
  const TriangularMdp base = build_with(KernelIsa::generic), best = build_with(available.back());
  ASSERT_EQ(base.state_count(), best.state_count());
  std::size_t compared = 0;
  for (StateId s = 0; s < base.state_count(); ++s) {
    const auto& a = base.state(s).choices;
    const auto& b = best.state(s).choices;
    ASSERT_EQ(a.size(), b.size()) << "state " << s;
    for (std::size_t c = 0; c < a.size(); ++c) {
      std::map<StateId, std::pair<double, double>> p;  // target -> (baseline, FMA build)
      for (const Transition& t : a[c].transitions) p[t.target].first = t.probability;
      for (const Transition& t : b[c].transitions) p[t.target].second = t.probability;
      for (const auto& [target, pq] : p) {
        // Two estimates of one probability from 2,000 particles each: their difference has a
        // standard deviation of at most sqrt(2 p (1 - p) / N); 5 of them (plus one particle) are
        // not reached by chance over a few hundred transitions.
        const double pm = 0.5 * (pq.first + pq.second);
        EXPECT_LE(std::abs(pq.first - pq.second), 5.0 * std::sqrt(2.0 * pm * (1.0 - pm) / 2000.0) + 1.0 / 2000.0)
            << "state " << s << " choice " << c << " target " << target;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 30u);
}

}  // namespace
}  // namespace tradeoff
