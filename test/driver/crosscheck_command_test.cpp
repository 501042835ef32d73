// `tradeoff crosscheck` end to end (the real executable, run through run_process): exit codes
// and messages when PRISM is missing or misconfigured, and — when the real programs are found
// through TRADEOFF_PRISM / TRADEOFF_PRISM_GAMES — agreement on the exported tiny scenario, a
// paper scenario and an MDP with two localization modules.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "abstraction/mdp_json.h"
#include "common/input_error.h"
#include "driver/prism_installation.h"
#include "driver/process_runner.h"
#include "solver/random_mdp.h"
#include "solver/schedule.h"
#include "test/driver/prism_fixture.h"
#include "test/external_programs.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CrosscheckCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("tradeoff-crosscheck-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    fs::create_directories(out_);
    fs::copy_file(test::prism_fixture("tiny-scenario/mdp.json"), out_ / "mdp.json");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(out_);
  }
  int run(std::vector<std::string> args) {
    ProcessSpec spec;
    spec.argv = {TRADEOFF_BINARY, "crosscheck"};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.log_path = (out_.parent_path() / (out_.filename().string() + ".log")).string();
    spec.timeout_s = 600;
    ProcessResult r = run_process(spec);
    output_ = test::slurp(spec.log_path);
    fs::remove(spec.log_path);
    return r.status == ProcessStatus::exited ? r.exit_code : -1;
  }
  fs::path out_;
  std::string output_;
};

TEST_F(CrosscheckCommand, MissingPrismIsExitCode3WithHowToFixIt) {
  EXPECT_EQ(run({out_.string(), "--only", "prism", "--prism", (out_ / "no-prism").string()}), 3);
  EXPECT_THAT(output_, HasSubstr("PRISM not found"));
  EXPECT_THAT(output_, HasSubstr("TRADEOFF_PRISM=PATH"));
}

TEST_F(CrosscheckCommand, BadOptionsAreInputErrors) {
  EXPECT_EQ(run({out_.string(), "--prism-javamaxmem", "lots"}), 2);
  EXPECT_THAT(output_, HasSubstr("--prism-javamaxmem"));
  EXPECT_EQ(run({out_.string(), "--prism-timeout", "0"}), 2);
  EXPECT_EQ(run({out_.string(), "--only", "storm"}), 2);
  EXPECT_EQ(run({(out_ / "missing").string()}), 2);
  EXPECT_THAT(output_, HasSubstr("no mdp.json"));
}

// Why PRISM or PRISM-games cannot run here ("" when both are found), for a skip message.
std::string missing_program(const fs::path& scratch) {
  for (PrismProgram p : {PrismProgram::prism, PrismProgram::prism_games}) {
    try {
      PrismLocateOptions o;
      o.scratch_dir = scratch.string();
      locate_prism(p, o);
    } catch (const ExternalError& e) {
      return std::string(program_name(p)) + " is not installed here (set " + program_environment(p) + "): " + e.what();
    }
  }
  return "";
}

TEST_F(CrosscheckCommand, RealProgramsAgreeOnTheTinyScenario) {
  if (const std::string why = missing_program(out_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("the end-to-end crosscheck is skipped: " << why);
  EXPECT_EQ(run({out_.string()}), 0) << output_;
  EXPECT_THAT(output_, HasSubstr("front: agrees"));
  EXPECT_THAT(output_, HasSubstr("the solvers agree within the stated tolerances"));
  // The fixture is a version-1 mdp.json: no reward spread, so no interval MDP, and it says so.
  EXPECT_THAT(output_, HasSubstr("Interval MDP: not checked"));
  EXPECT_TRUE(fs::exists(out_ / "prism" / "crosscheck.txt"));
  EXPECT_TRUE(fs::exists(out_ / "prism" / "games-pareto-P_targ-P_coll-E_energy" / "prism.log"));
}

// The interval MDP of a fresh `run` of tiny: the robust optima and the guarantees of its four
// validated schedules (two of them randomized LP answers) against PRISM's IMDP engine.
TEST_F(CrosscheckCommand, RealPrismImdpEngineAgreesOnTheRobustValuesOfAFreshRun) {
  if (const std::string why = missing_program(out_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("the interval-MDP crosscheck is skipped: " << why);
  const fs::path fresh = out_ / "fresh";
  ProcessSpec spec;
  spec.argv = {TRADEOFF_BINARY, "run", std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml", "-o",
               fresh.string(), "--particles", "500", "--runs", "200", "--no-figures", "-q"};
  spec.log_path = (out_ / "run.log").string();
  spec.timeout_s = 600;
  ASSERT_EQ(run_process(spec).exit_code, 0) << test::slurp(spec.log_path);
  // A partial run writes its own report and leaves the whole run's crosscheck.txt alone.
  fs::create_directories(fresh / "prism");
  std::ofstream(fresh / "prism" / "crosscheck.txt") << "the report of an earlier whole run\n";
  EXPECT_EQ(run({fresh.string(), "--only", "prism"}), 0) << output_;
  EXPECT_EQ(test::slurp((fresh / "prism" / "crosscheck.txt").string()), "the report of an earlier whole run\n");
  EXPECT_THAT(test::slurp((fresh / "prism" / "crosscheck-prism.txt").string()), HasSubstr("interval MDP: agrees"));
  EXPECT_THAT(output_, HasSubstr("wrote " + (fresh / "prism" / "crosscheck-prism.txt").string()));
  EXPECT_THAT(output_, HasSubstr("interval MDP: agrees"));
  EXPECT_THAT(output_, HasSubstr("guarantee of tradeoff"));
  for (int k = 0; k <= 4; ++k)
    EXPECT_TRUE(fs::exists(fresh / "prism" / ("robust-sched-" + std::to_string(k)) / "prism.log")) << k;
}

// A paper scenario, not only tiny: unicycle-narrow (27 waypoints, collisions on several laws, about
// ten Pareto vertices) abstracted at 1000 particles per belief instead of 10^4, so that PRISM-games'
// Pareto set takes about a minute. Every vertex, both queries and three vertices' PRISM strategies
// must agree within the tolerances of docs/prism-driver.md.
TEST_F(CrosscheckCommand, RealProgramsAgreeOnAPaperScenarioAtReducedParticles) {
  if (const std::string why = missing_program(out_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("the crosscheck of a paper scenario is skipped: " << why);
  const fs::path paper = out_ / "unicycle-narrow";
  ProcessSpec abstract;
  abstract.argv = {TRADEOFF_BINARY, "abstract",
                   std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/unicycle-narrow.yaml", "-o",
                   paper.string(), "--particles", "1000", "-q"};
  abstract.log_path = (out_ / "abstract.log").string();
  abstract.timeout_s = 600;
  ProcessResult a = run_process(abstract);
  ASSERT_TRUE(a.status == ProcessStatus::exited && a.exit_code == 0) << test::slurp(abstract.log_path);

  EXPECT_EQ(run({paper.string(), "--vertex-strategies", "3"}), 0) << output_;
  EXPECT_THAT(output_, HasSubstr("front: agrees"));
  EXPECT_THAT(output_, HasSubstr("interval MDP: agrees"));
  EXPECT_THAT(output_, HasSubstr("the solvers agree within the stated tolerances"));
  // Enough of a front to be a test: at least five vertices, found by both programs.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(output_, m, std::regex(R"(Pareto vertices: (\d+) embedded \(exact\), (\d+) PRISM-games)")))
      << output_;
  EXPECT_GE(std::stoi(m[1]), 5) << output_;
  EXPECT_EQ(m[1], m[2]) << output_;
  EXPECT_THAT(output_, HasSubstr("vertex   3: PRISM value"));
}

// A synthetic two-module MDP with the data of an abstraction's interval MDP: every transition's
// outcome carries the choice's mean rewards, no spread within, and a range twice the mean.
TriangularMdp two_module_mdp_with_spread() {
  TriangularMdp mdp = random_triangular_mdp(two_module_options(4, 2, 400));
  for (StateId s = 0; s < mdp.state_count(); ++s)
    for (Choice& c : mdp.state(s).choices) {
      if (c.energy_j == 0.0 && c.energy_loc_j == 0.0 && c.duration_s == 0.0) continue;
      RewardSpread sp;
      sp.outcome_mean.assign(c.transitions.size(), {c.energy_j, c.energy_loc_j, c.duration_s});
      sp.range = {2 * c.energy_j, 2 * c.energy_loc_j, 2 * c.duration_s};
      c.spread = sp;
    }
  return mdp;
}

// `tradeoff crosscheck` on an MDP with two localization modules (gnss, lidar) against the real
// PRISM and PRISM-games: the front, both queries, two vertices' PRISM strategies (read back by
// their module action names on_gnss, sbo_lidar, ...) and the interval MDP with every module's
// sigma_on; then `pareto --solver prism-games` and `schedule --solver prism` on it.
TEST_F(CrosscheckCommand, RealProgramsAgreeOnATwoModuleMdp) {
  if (const std::string why = missing_program(out_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("the two-module crosscheck is skipped: " << why);
  const fs::path dir = out_ / "modules";
  fs::create_directories(dir);
  const TriangularMdp mdp = two_module_mdp_with_spread();
  ASSERT_FALSE(mdp.structure_defect().has_value());
  {
    std::ofstream json(dir / "mdp.json");
    write_mdp_json(mdp, json);
  }
  EXPECT_EQ(run({dir.string(), "--vertex-strategies", "2"}), 0) << output_;
  EXPECT_THAT(output_, HasSubstr("front: agrees"));
  EXPECT_THAT(output_, HasSubstr("interval MDP: agrees"));
  EXPECT_THAT(output_, HasSubstr("sigma_on:gnss"));
  EXPECT_THAT(output_, HasSubstr("sigma_on:lidar"));
  EXPECT_THAT(output_, HasSubstr("vertex   2: PRISM value"));
  EXPECT_THAT(output_, HasSubstr("the solvers agree within the stated tolerances"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(output_, m, std::regex(R"(Pareto vertices: (\d+) embedded \(exact\), (\d+) PRISM-games)")))
      << output_;
  EXPECT_GE(std::stoi(m[1]), 3) << output_;
  EXPECT_EQ(m[1], m[2]) << output_;

  auto tool = [&](std::vector<std::string> args) {
    ProcessSpec spec;
    spec.argv = {TRADEOFF_BINARY};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.log_path = (out_ / "tool.log").string();
    spec.timeout_s = 600;
    const ProcessResult r = run_process(spec);
    output_ = test::slurp(spec.log_path);
    return r.status == ProcessStatus::exited ? r.exit_code : -1;
  };
  EXPECT_EQ(tool({"pareto", dir.string(), "--solver", "prism-games"}), 0) << output_;
  EXPECT_THAT(output_, HasSubstr("wrote"));
  // PRISM's strategy for a constrained query, mapped back through the module actions: a schedule
  // of the two modules that meets the bound on our MDP.
  const fs::path csv = out_ / "prism-lp.csv";
  EXPECT_EQ(tool({"schedule", dir.string(), "--solver", "prism", "--minimize", "E_energy", "--subject-to",
                  "P_targ>=0.99", "-o", csv.string()}),
            0)
      << output_;
  const Schedule s = read_schedule_csv(csv.string());
  EXPECT_EQ(s.module_names(), (std::vector<std::string>{"gnss", "lidar"}));
  EXPECT_GE(evaluate_schedule(mdp, s).p_targ, 0.99 - 1e-6) << output_;
}

}  // namespace
}  // namespace tradeoff
