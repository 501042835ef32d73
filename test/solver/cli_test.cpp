// `tradeoff pareto` and `tradeoff schedule` end to end on the tiny PRISM model, written as an
// mdp.json (general MDP): the files exist, pareto.csv has the known vertices, schedule.csv of
// a query evaluates back to the query's optimum, bad options give exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "abstraction/mdp_json.h"
#include "solver/random_mdp.h"
#include "solver/schedule.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

// Per-process names: ctest -j runs these tests in parallel processes, possibly from two build trees.
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

int run(const std::string& args, std::string* out = nullptr) {
  const fs::path log = scratch("solver_cli_test.log");
  const std::string cmd = std::string(TRADEOFF_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (out) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *out = ss.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SolverCli, ParetoOnTinyPrismModel) {
  const fs::path dir = scratch("solver_cli_tiny");
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_mdp_json(test::tiny_nm_mdp(), (dir / "mdp.json").string());
  std::string out;
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0) << out;
  EXPECT_EQ(read(dir / "pareto.csv"),
            "vertex,P_targ,P_coll,E_energy\n1,0.98,0.02,5\n2,0.891,0.1,2.35\n3,0.855,0.145,1.9\n4,0.8,0,3.5\n");
  EXPECT_TRUE(fs::exists(dir / "pareto.json"));
  // Deterministic: a second run writes identical files.
  const std::string json = read(dir / "pareto.json");
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0);
  EXPECT_EQ(read(dir / "pareto.json"), json);
  EXPECT_EQ(run("pareto " + dir.string() + " --objectives P_targ,Bogus", &out), 2);
  fs::remove_all(dir);
  fs::remove(scratch("solver_cli_test.log"));
}

TEST(SolverCli, ScheduleForAQueryEvaluatesBack) {
  const fs::path dir = scratch("solver_cli_tri");
  fs::remove_all(dir);
  fs::create_directories(dir);
  RandomTriangularOptions o;
  o.waypoints = 10;
  const TriangularMdp mdp = random_triangular_mdp(o);
  write_mdp_json(mdp, (dir / "mdp.json").string());
  std::string out;
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0) << out;
  EXPECT_NE(out.find("sigma_on"), std::string::npos);
  ASSERT_EQ(run("schedule " + dir.string() + " --vertex 1", &out), 0) << out;
  // Beside schedule.csv, the DTMC that fixes it for PRISM, with sched defined (no other is accepted).
  const std::string fixed = read(dir / "schedule.prism");
  EXPECT_NE(fixed.find("\ndtmc\n"), std::string::npos);
  EXPECT_NE(fixed.find("const int sched = 1;"), std::string::npos);
  EXPECT_NE(fixed.find("//   1: Pareto vertex 1 of "), std::string::npos);
  EXPECT_NE(read(dir / "schedule.props").find("P=? [ F \"targ\" ]"), std::string::npos);
  EXPECT_NE(out.find("schedule.prism"), std::string::npos) << out;
  EXPECT_EQ(run("schedule " + dir.string() + " --vertex 1 -o " + (dir / "s.prism").string(), &out), 2);
  EXPECT_FALSE(fs::exists(dir / "s.prism"));
  ASSERT_EQ(run("schedule " + dir.string() + " --minimize E_energy --subject-to \"P_targ>=0.9\"", &out), 0) << out;
  const Schedule s = read_schedule_csv((dir / "schedule.csv").string());
  const ObjectiveValues v = evaluate_schedule(mdp, s);
  EXPECT_GE(v.p_targ, 0.9 - 1e-9);
  // Infeasible: exit 1, the closest values printed, no file written.
  fs::remove(dir / "schedule.csv");
  EXPECT_EQ(run("schedule " + dir.string() + " --maximize P_targ --subject-to \"E_energy<=1\"", &out), 1);
  EXPECT_NE(out.find("infeasible"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "schedule.csv"));
  EXPECT_EQ(run("schedule " + dir.string() + " --vertex 999", &out), 2);
  EXPECT_EQ(run("schedule " + dir.string(), &out), 2);
  fs::remove_all(dir);
  fs::remove(scratch("solver_cli_test.log"));
}

}  // namespace
}  // namespace tradeoff
