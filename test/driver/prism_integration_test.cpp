// Runs the real PRISM and PRISM-games (found through TRADEOFF_PRISM / TRADEOFF_PRISM_GAMES or
// PATH; each test is skipped, visibly, when its program is absent) on scenarios/tiny.yaml:
// PRISM-games' Pareto vertices equal the embedded solver's within the stated tolerance, PRISM's
// LP value equals our LP's, the strategy PRISM exports achieves PRISM's value on our MDP, and
// errors, timeouts and out-of-memory of the real programs are reported with their logs.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <optional>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "common/input_error.h"
#include "driver/crosscheck.h"
#include "driver/prism_solver.h"
#include "solver/pareto_front.h"
#include "solver/query.h"
#include "test/external_programs.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const TriangularMdp& tiny_mdp() {
  static const TriangularMdp mdp = [] {
    Scenario sc = load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml");
    BuildOptions options;
    options.particles = 500;
    options.show_progress = false;
    return build_mdp(sc, options);
  }();
  return mdp;
}

// nullopt (with the reason in `why`) when the program is not installed; probed once per program.
std::optional<PrismInstallation> find(PrismProgram program, std::string& why) {
  static std::optional<PrismInstallation> found[2];
  static std::string reason[2];
  static bool probed[2] = {false, false};
  const int k = program == PrismProgram::prism ? 0 : 1;
  if (!probed[k]) {
    probed[k] = true;
    try {
      PrismLocateOptions o;
      o.scratch_dir =
          (fs::temp_directory_path() / ("tradeoff-locate-" + std::to_string(getpid()))).string();
      found[k] = locate_prism(program, o);
      fs::remove_all(o.scratch_dir);
    } catch (const ExternalError& e) {
      reason[k] = e.what();
    }
  }
  why = reason[k];
  return found[k];
}

#define REQUIRE_PROGRAM(program)                                                          \
  do {                                                                                    \
    std::string why;                                                                      \
    if (!find(program, why)) {                                                            \
      TRADEOFF_SKIP_WITHOUT_PRISM(program_name(program)                                  \
                                  << " is not installed here, so this test of the real "  \
                                  << "program is skipped (set "                            \
                                  << program_environment(program)                          \
                                  << " to its launcher to run it): " << why);              \
    }                                                                                     \
  } while (0)

class PrismIntegration : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("tradeoff-prism-it-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    fs::create_directories(out_);
    options_.timeout_s = 300;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(out_);
  }
  // True if a live process has its working directory under `dir`.
  static bool process_running_in(const fs::path& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator("/proc", ec)) {
      std::error_code link_ec;
      fs::path cwd = fs::read_symlink(entry.path() / "cwd", link_ec);
      if (!link_ec && cwd.string().rfind(dir.string(), 0) == 0) return true;
    }
    return false;
  }
  Query energy_query(const ParetoFront& front) {
    double lo = 1, hi = 0, coll = 0;
    for (const auto& v : front.vertices) {
      lo = std::min(lo, v.values.p_targ);
      hi = std::max(hi, v.values.p_targ);
      coll = std::max(coll, v.values.p_coll);
    }
    Query q;
    q.optimize = Objective::e_energy;
    q.constraints = {{Objective::p_targ, Relation::at_least, std::floor((lo + hi) / 2 * 1e4) / 1e4},
                     {Objective::p_coll, Relation::at_most, std::ceil(coll * 1e4) / 1e4}};
    return q;
  }
  fs::path out_;
  PrismOptions options_;
  const std::vector<Objective> objectives_ = {Objective::p_targ, Objective::p_coll,
                                              Objective::e_energy};
};

TEST_F(PrismIntegration, GamesParetoVerticesEqualEmbeddedWithinTolerance) {
  REQUIRE_PROGRAM(PrismProgram::prism_games);
  const TriangularMdp& mdp = tiny_mdp();
  ParetoFront front = compute_pareto_front(mdp, objectives_);
  PrismParetoResult games = prism_games_pareto(mdp, objectives_, options_, out_.string(), 0.0);
  EXPECT_THAT(games.solver, HasSubstr("PRISM-games"));
  EXPECT_TRUE(fs::exists(games.log_path));
  EXPECT_TRUE(fs::exists(fs::path(games.run_dir) / "model-games.prism"));
  ParetoComparison cmp = compare_fronts(front, games);
  for (const auto& row : cmp.rows) {
    EXPECT_TRUE(row.within) << "embedded vertex " << row.embedded << ", PRISM-games vertex "
                            << row.prism << " (log " << games.log_path << ")";
  }
  EXPECT_TRUE(cmp.agree);
  EXPECT_EQ(games.vertices.size(), front.vertices.size());
}

TEST_F(PrismIntegration, LpStrategyAchievesPrismsValueOnOurMdp) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  const TriangularMdp& mdp = tiny_mdp();
  ParetoFront front = compute_pareto_front(mdp, objectives_);
  Query q = energy_query(front);
  QueryResult ours = solve_query(mdp, q);
  ASSERT_EQ(ours.status, QueryStatus::optimal);
  PrismQueryResult lp = prism_lp_schedule(mdp, q, options_, out_.string());
  EXPECT_THAT(lp.solver, HasSubstr("PRISM 4."));
  ASSERT_EQ(lp.status, QueryStatus::optimal) << lp.log_path;
  EXPECT_TRUE(kPrismLpTolerance.accepts(lp.prism_value, ours.values.energy_j))
      << lp.prism_value << " vs " << ours.values.energy_j;
  ASSERT_TRUE(lp.has_strategy);
  ASSERT_TRUE(lp.schedule.has_value());
  // The adversary, read back through the states file, achieves PRISM's value on our MDP and
  // meets the constraints (6 printed digits: within 1e-4 relative).
  EXPECT_TRUE(kAdversaryTolerance.accepts(lp.evaluated.energy_j, lp.prism_value))
      << lp.evaluated.energy_j << " vs " << lp.prism_value;
  EXPECT_GE(lp.evaluated.p_targ, q.constraints[0].bound - 1e-5);
  EXPECT_LE(lp.evaluated.p_coll, q.constraints[1].bound + 1e-5);
  // The (i, j) schedule gives the same values as the policy.
  ObjectiveValues via_schedule = evaluate_schedule(mdp, *lp.schedule);
  EXPECT_NEAR(via_schedule.energy_j, lp.evaluated.energy_j, 1e-9 * lp.evaluated.energy_j);
  QueryComparison cmp = compare_query(q, ours, lp);
  EXPECT_TRUE(cmp.agree);
}

// For every Pareto point, constrain the other objectives at its values: PRISM's LP strategy
// reproduces the vertex on our MDP.
TEST_F(PrismIntegration, LpStrategiesReproduceEveryVertex) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  const TriangularMdp& mdp = tiny_mdp();
  ParetoFront front = compute_pareto_front(mdp, objectives_);
  ASSERT_FALSE(front.vertices.empty());
  for (std::size_t k = 0; k < front.vertices.size(); ++k) {
    Query q = point_query(objectives_, front.vertices[k].values, Objective::e_energy);
    PrismQueryResult lp =
        prism_lp_schedule(mdp, q, options_, out_.string(), "lp-vertex-" + std::to_string(k + 1));
    VertexStrategyCheck c = compare_vertex_strategy(front, static_cast<int>(k), lp,
                                                    Objective::e_energy);
    EXPECT_TRUE(c.agree) << "vertex " << k + 1 << ": PRISM " << lp.prism_value << ", log "
                         << lp.log_path;
  }
}

TEST_F(PrismIntegration, ValueIterationAgreesWithLp) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  const TriangularMdp& mdp = tiny_mdp();
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  q.constraints = {{Objective::p_coll, Relation::at_most, 0.05}};
  QueryResult ours = solve_query(mdp, q);
  PrismQueryResult vi = prism_query_value(mdp, q, options_, out_.string());
  EXPECT_EQ(vi.method, "value iteration");
  EXPECT_FALSE(vi.has_strategy);
  EXPECT_TRUE(compare_query(q, ours, vi).agree) << vi.prism_value << " vs " << ours.values.p_targ;
}

TEST_F(PrismIntegration, InfeasibleQueryIsAStatusNotAnError) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = {{Objective::p_targ, Relation::at_least, 1.0},
                   {Objective::p_coll, Relation::at_least, 0.5}};
  PrismQueryResult lp = prism_lp_schedule(tiny_mdp(), q, options_, out_.string());
  EXPECT_EQ(lp.status, QueryStatus::infeasible);
  EXPECT_TRUE(std::isnan(lp.prism_value));
  EXPECT_FALSE(lp.has_strategy);
  EXPECT_EQ(solve_query(tiny_mdp(), q).status, QueryStatus::infeasible);
}

TEST_F(PrismIntegration, ErrorLineOfTheRealProgramNamesTheLog) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  options_.extra_args = {"-nosuchswitch"};
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  try {
    prism_query_value(tiny_mdp(), q, options_, out_.string());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Unknown switch -nosuchswitch"));
    EXPECT_THAT(e.log_path(), HasSubstr("prism.log"));
    EXPECT_TRUE(fs::exists(e.log_path()));
  }
}

TEST_F(PrismIntegration, TimeoutKillsJavaAndLeavesNothingRunning) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  // Locate first (with a normal timeout; the result is cached), so that only the
  // model-checking run times out: the JVM alone takes longer than 0.3 s to start.
  locate(PrismProgram::prism, options_, out_.string());
  options_.timeout_s = 0.3;
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  try {
    prism_lp_schedule(tiny_mdp(), q, options_, out_.string());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("timed out after 0.3 s"));
    EXPECT_THAT(e.what(), HasSubstr("--prism-timeout"));
    EXPECT_TRUE(fs::exists(e.log_path()));
  }
  EXPECT_FALSE(process_running_in(out_));
}

TEST_F(PrismIntegration, OutOfMemoryIsReported) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  options_.java_max_mem = "3m";
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  try {
    prism_query_value(tiny_mdp(), q, options_, out_.string());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ran out of memory"));
    EXPECT_THAT(e.what(), HasSubstr("--prism-javamaxmem"));
  }
}

// The real launcher with a heap too small for the JVM to start: the JVM's reason, not "exit code 1".
TEST_F(PrismIntegration, JvmThatCannotStartIsReportedWithItsReason) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  options_.java_max_mem = "1m";
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  try {
    prism_lp_schedule(tiny_mdp(), q, options_, out_.string());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Java virtual machine did not start: Too small maximum heap"));
    EXPECT_THAT(e.what(), HasSubstr("--prism-javamaxmem"));
    EXPECT_TRUE(fs::exists(e.log_path())) << e.log_path();
  }
}

TEST_F(PrismIntegration, OutputDirectoryWithSpacesQuotesAndSemicolons) {
  REQUIRE_PROGRAM(PrismProgram::prism);
  fs::path odd = out_ / "my out 'dir'; \"x\" $(y)";
  Query q;
  q.optimize = Objective::p_targ;
  q.maximize = true;
  PrismQueryResult lp = prism_lp_schedule(tiny_mdp(), q, options_, odd.string());
  EXPECT_EQ(lp.status, QueryStatus::optimal);
  EXPECT_EQ(fs::path(lp.run_dir).parent_path().parent_path(), fs::absolute(odd));
  EXPECT_TRUE(lp.has_strategy);
}

}  // namespace
}  // namespace tradeoff
