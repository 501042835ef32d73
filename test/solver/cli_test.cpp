// `tradeoff pareto` and `tradeoff schedule` end to end on the tiny PRISM model, written as an
// mdp.json (general MDP): the files exist, pareto.csv has the known vertices, schedule.csv of
// a query evaluates back to the query's optimum, bad options give exit code 2; an MDP with two
// localization modules through pareto, schedule (--vertex, --mix, --subject-to, --sigma) and export.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "abstraction/mdp_json.h"
#include "solver/random_mdp.h"
#include "solver/reference_schedules.h"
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

// pareto.csv's rows: vertex, P_targ, P_coll, E_energy (then their error bars).
std::vector<std::array<double, 3>> pareto_rows(const fs::path& csv) {
  std::vector<std::array<double, 3>> rows;
  std::istringstream in(read(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("vertex,P_targ,P_coll,E_energy,", 0), 0u) << line;
  while (std::getline(in, line)) {
    std::array<double, 4> v{};
    std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]);
    rows.push_back({v[1], v[2], v[3]});
  }
  return rows;
}

TEST(SolverCli, RandomizedScheduleIsExplainedAndTheNearestDeterministicVertexOffered) {
  const fs::path dir = scratch("solver_cli_randomized");
  fs::remove_all(dir);
  fs::create_directories(dir);
  RandomTriangularOptions o;
  o.waypoints = 10;
  const TriangularMdp mdp = random_triangular_mdp(o);
  write_mdp_json(mdp, (dir / "mdp.json").string());
  std::string out;
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0) << out;
  const auto vertices = pareto_rows(dir / "pareto.csv");
  ASSERT_GE(vertices.size(), 3u);
  // A P_targ floor between the vertices' P_targ values, where the cheapest schedule mixes two.
  double floor = 0.0;
  for (std::size_t k = 0; k + 1 < vertices.size() && floor == 0.0; ++k) {
    const double f = (vertices[k][0] + vertices[k + 1][0]) / 2;
    ASSERT_EQ(run("schedule " + dir.string() + " --minimize E_energy --subject-to \"P_targ>=" + std::to_string(f) + "\"",
                  &out), 0) << out;
    if (out.find("randomized states: 0 on this path, 0 in all") == std::string::npos) floor = f;
  }
  ASSERT_GT(floor, 0.0) << "no randomized answer found";
  // The view says what a randomized row is and how a robot carries it out.
  EXPECT_NE(out.find("drawn at random; shown:"), std::string::npos) << out;
  EXPECT_NE(out.find("the robot draws one action at random, with the probabilities shown"), std::string::npos) << out;
  EXPECT_EQ(out.find("(follow "), std::string::npos) << out;
  // The nearest deterministic schedule: by pareto.csv, the cheapest vertex with P_targ >= floor.
  std::size_t expected = 0;
  for (std::size_t k = 0; k < vertices.size(); ++k)
    if (vertices[k][0] >= floor && (!expected || vertices[k][2] < vertices[expected - 1][2])) expected = k + 1;
  ASSERT_GT(expected, 0u);
  const std::string said = "nearest deterministic schedule: Pareto vertex " + std::to_string(expected) + ",";
  EXPECT_NE(out.find(said), std::string::npos) << out;
  EXPECT_NE(out.find("  write it with: tradeoff schedule " + dir.string() + " --vertex " + std::to_string(expected) + "\n"),
            std::string::npos)
      << out;
  // A deterministic answer gets no such line.
  ASSERT_EQ(run("schedule " + dir.string() + " --vertex 1", &out), 0) << out;
  EXPECT_EQ(out.find("nearest deterministic"), std::string::npos) << out;
  // A mixture names the vertices it mixes.
  ASSERT_EQ(run("schedule " + dir.string() + " --mix 1:0.5,2:0.5", &out), 0) << out;
  EXPECT_NE(out.find("deterministic schedules it mixes: vertices 1, 2\n"), std::string::npos) << out;
  fs::remove_all(dir);
  fs::remove(scratch("solver_cli_test.log"));
}

TEST(SolverCli, RobustFailureSaysHowMuchItMissesAndHowManyParticlesMightPass) {
  const fs::path dir = scratch("solver_cli_robust");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const TriangularMdp mdp = test::one_waypoint_counted_mdp();
  write_mdp_json(mdp, (dir / "mdp.json").string());
  std::string out;
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0) << out;
  // Vertex 1 (`on`) estimates P_targ 0.9 from 100 particles; its 95% guarantee is lower. At a
  // floor of 0.88 the estimate passes by 0.02 and the guarantee misses.
  ASSERT_EQ(run("schedule " + dir.string() + " --robust --minimize E_energy --subject-to \"P_targ>=0.88\"", &out), 1)
      << out;
  EXPECT_NE(out.find("no candidate meets the constraints with 95% confidence"), std::string::npos) << out;
  EXPECT_NE(out.find("nearest to passing: vertex 1\n"), std::string::npos) << out;
  const auto at = out.find("  P_targ>=0.88: guaranteed ");
  ASSERT_NE(at, std::string::npos) << out;
  double g = 0.0, estimate = 0.0, miss = 0.0;
  ASSERT_EQ(std::sscanf(out.c_str() + at, "  P_targ>=0.88: guaranteed %lf, estimate %lf: misses by %lf", &g, &estimate,
                        &miss), 3)
      << out.substr(at);
  EXPECT_NEAR(estimate, 0.9, 1e-12);
  EXPECT_NEAR(miss, 0.88 - g, 1e-6);
  // N' = 100 (width / margin)^2 with width 0.9 - g and margin 0.02, rounded up to two digits.
  const double need = 100 * ((0.9 - g) / 0.02) * ((0.9 - g) / 0.02);
  double step = 1;
  while (need / step >= 100) step *= 10;
  const auto rounded = static_cast<long>(std::ceil(need / step) * step);
  EXPECT_NE(out.find("estimated particles for it to pass: about " + std::to_string(rounded) + " (this MDP has 100)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("no schedule written"), std::string::npos) << out;
  // Above every estimate: relax the constraints, no particle count.
  ASSERT_EQ(run("schedule " + dir.string() + " --robust --minimize E_energy --subject-to \"P_targ>=0.95\"", &out), 1)
      << out;
  EXPECT_NE(out.find("no particle count makes it pass; relax the constraints instead"), std::string::npos) << out;
  EXPECT_EQ(out.find("estimated particles"), std::string::npos) << out;
  fs::remove_all(dir);
  fs::remove(scratch("solver_cli_test.log"));
}

// Two modules (gnss, lidar) through the CLI: the table names every module's sigma_on, the
// schedules written for a vertex, a mixture, a query and sigma_on:lidar are two-module
// schedule.csv files that evaluate (in this process, on the MDP) to what the front and the
// reference schedule give, the path view names the modules, and export names their actions.
TEST(SolverCli, TwoModuleMdpThroughParetoScheduleAndExport) {
  const fs::path dir = scratch("solver_cli_modules");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(6, 7, 400));
  write_mdp_json(mdp, (dir / "mdp.json").string());
  std::string out;
  ASSERT_EQ(run("pareto " + dir.string(), &out), 0) << out;
  EXPECT_NE(out.find("sigma_on:gnss "), std::string::npos) << out;
  EXPECT_NE(out.find("sigma_on:lidar "), std::string::npos) << out;
  EXPECT_NE(out.find("relative to sigma_on:gnss"), std::string::npos) << out;
  const auto rows = pareto_rows(dir / "pareto.csv");
  ASSERT_GE(rows.size(), 3u);
  EXPECT_NE(read(dir / "pareto.json").find("\"sigma_on_by_module\""), std::string::npos);

  auto values_of = [&](const std::string& file) { return evaluate_schedule(mdp, read_schedule_csv((dir / file).string())); };
  ASSERT_EQ(run("schedule " + dir.string() + " --vertex 2 -o " + (dir / "v2.csv").string(), &out), 0) << out;
  EXPECT_EQ(read(dir / "v2.csv").rfind("i,j,m,on:gnss,on:lidar,off,sbo:gnss,sbo:lidar,end\n0,0,-,", 0), 0u);
  EXPECT_NE(out.find("gnss: on during laws:"), std::string::npos) << out;
  EXPECT_NE(out.find("lidar: on during laws:"), std::string::npos) << out;
  const ObjectiveValues v2 = values_of("v2.csv");
  EXPECT_NEAR(v2.p_targ, rows[1][0], 1e-9);
  EXPECT_NEAR(v2.energy_j, rows[1][2], 1e-9 * rows[1][2]);

  ASSERT_EQ(run("schedule " + dir.string() + " --mix 1:0.25,3:0.75 -o " + (dir / "mix.csv").string(), &out), 0) << out;
  const ObjectiveValues mix = values_of("mix.csv");
  EXPECT_NEAR(mix.p_coll, 0.25 * rows[0][1] + 0.75 * rows[2][1], 1e-9);
  EXPECT_NEAR(mix.energy_j, 0.25 * rows[0][2] + 0.75 * rows[2][2], 1e-9 * rows[0][2]);

  const double bound = 0.5 * (rows.front()[0] + rows.back()[0]);
  ASSERT_EQ(run("schedule " + dir.string() + " --minimize E_energy --subject-to \"P_targ>=" + std::to_string(bound) +
                    "\" -o " + (dir / "lp.csv").string(),
                &out),
            0)
      << out;
  EXPECT_GE(values_of("lp.csv").p_targ, bound - 1e-9);

  ASSERT_EQ(run("schedule " + dir.string() + " --sigma on:lidar -o " + (dir / "lidar.csv").string(), &out), 0) << out;
  EXPECT_NE(out.find("schedule: sigma_on:lidar"), std::string::npos) << out;
  EXPECT_NE(out.find("switch lidar on before waypoint 1"), std::string::npos) << out;
  const ObjectiveValues lidar = test::evaluate_choices(mdp, sigma_on_choices(mdp, 1));
  EXPECT_NEAR(values_of("lidar.csv").energy_j, lidar.energy_j, 1e-9 * lidar.energy_j);
  EXPECT_EQ(run("schedule " + dir.string() + " --sigma on:uwb", &out), 2);
  EXPECT_NE(out.find("on:gnss, on:lidar"), std::string::npos) << out;

  const fs::path ex = dir / "export";
  ASSERT_EQ(run("export " + dir.string() + " -o " + ex.string(), &out), 0) << out;
  EXPECT_NE(read(ex / "model.prism").find("[on_lidar] s=0 "), std::string::npos);
  EXPECT_NE(read(ex / "model.prism").find("label \"by_lidar\" = lastmod=1;"), std::string::npos);
  EXPECT_NE(read(ex / "model.tra").find(" on_gnss\n"), std::string::npos);
  EXPECT_NE(read(ex / "model-sched.prism").find("//   3: sigma_on:lidar"), std::string::npos);
  EXPECT_NE(read(ex / "model.dot").find("on:lidar "), std::string::npos);
  fs::remove_all(dir);
  fs::remove(scratch("solver_cli_test.log"));
}

}  // namespace
}  // namespace tradeoff
