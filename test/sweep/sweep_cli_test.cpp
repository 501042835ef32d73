// `tradeoff sweep` as users run it: a local sweep whose design directories are ordinary `run`
// outputs (byte for byte), resuming that skips finished designs and reruns changed ones, the
// same summaries for any thread count, an interrupted sweep that loses no finished design, a
// failing design that leaves the rest summarised, and bad sweeps refused before anything runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = TRADEOFF_SOURCE_DIR;

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The tiny test sweep with its base made absolute and `extra` lines appended (later keys win
// nowhere in YAML, so `extra` only adds keys the text does not have).
std::string tiny_sweep(const std::string& particles = "500", const std::string& runs = "300",
                       const std::string& requirements = "[P_targ >= 0.9, P_coll <= 0.05]") {
  return "name: tiny-sweep\nbase: " + kSource + "/scenarios/tiny.yaml\nset:\n  abstraction.particles: " + particles +
         "\naxes:\n  localization_module.on_power_w: [4, 8]\n  localization_module.boot_time_s: {from: 2, to: 5, step: 3}\n"
         "requirements: " + requirements + "\nrun: {runs: " + runs + ", figures: false}\n";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepCli, DesignsAreOrdinaryRunsAndTheSummaryListsThemAll) {
  ScratchDir dir;
  write(dir / "s.yaml", tiny_sweep());
  const CliResult r = run_cli({"sweep", dir / "s.yaml", "-o", dir / "out", "-j", "2"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("4 designs planned and checked"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 of 4 designs done, 0 failed"), std::string::npos) << r.out;
  // d3 = on_power_w 8, boot_time_s 2: the design directory equals a direct `tradeoff run`.
  const CliResult direct = run_cli({"run", dir / "out/plan/d3.yaml", "-o", dir / "direct", "--runs", "300",
                                    "--no-figures", "-j", "1", "-q"}, dir.path());
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  for (const char* f : {"mdp.json", "pareto.json", "pareto.csv", "validation.json", "model.prism", "scenario.yaml"})
    EXPECT_EQ(slurp(dir / "out/designs/d3/" + f), slurp(dir / "direct/" + f)) << f;
  const std::string scenario = slurp(dir / "out/designs/d3/scenario.yaml");
  EXPECT_NE(scenario.find("on_power_w: 8"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("boot_time_s: 2"), std::string::npos) << scenario;
  const auto csv = lines_of(slurp(dir / "out/sweep.csv"));
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0].rfind("design,localization_module.on_power_w,localization_module.boot_time_s,status,", 0), 0u);
  EXPECT_EQ(csv[3].rfind("d3,8,2,done,", 0), 0u) << csv[3];
  // The cheapest design is the one sweep.md calls best: with everything else equal, 4 W beats 8 W.
  const std::string md = slurp(dir / "out/sweep.md");
  EXPECT_TRUE(md.find("**Best design: d1**") != std::string::npos || md.find("**Best design: d2**") != std::string::npos) << md;
  for (const char* f : {"sweep.json", "plan.json", "sweep.yaml", "timing.csv", "figures/fronts.dat"})
    EXPECT_TRUE(fs::exists(dir / ("out/" + std::string(f)))) << f;
  for (const std::string& name : list_tree(dir / "out"))
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
}

TEST(SweepCli, ResumeSkipsFinishedDesignsAndRerunsOnlyWhatChanged) {
  ScratchDir dir;
  write(dir / "s.yaml", tiny_sweep());
  const std::vector<std::string> cmd = {"sweep", dir / "s.yaml", "-o", dir / "out", "-q", "--no-figures"};
  ASSERT_EQ(run_cli(cmd, dir.path()).exit_code, 0);
  const auto stamp = fs::last_write_time(dir / "out/designs/d2/mdp.json");
  const std::string csv = slurp(dir / "out/sweep.csv"), json = slurp(dir / "out/sweep.json"), md = slurp(dir / "out/sweep.md");
  const CliResult again = run_cli(cmd, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("0 to run, 4 already finished"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(dir / "out/designs/d2/mdp.json"), stamp);
  EXPECT_EQ(slurp(dir / "out/sweep.csv"), csv);
  // --collect rebuilds the same summaries from the design directories alone.
  ASSERT_EQ(run_cli({"sweep", dir / "out", "--collect", "--no-figures"}, dir.path()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "out/sweep.csv"), csv);
  EXPECT_EQ(slurp(dir / "out/sweep.json"), json);
  EXPECT_EQ(slurp(dir / "out/sweep.md"), md);
  // New requirements: answered from the designs' MDPs, nothing rerun.
  write(dir / "s.yaml", tiny_sweep("500", "300", "[P_targ >= 0.995]"));
  const CliResult req = run_cli(cmd, dir.path());
  ASSERT_LE(req.exit_code, 1) << req.err;
  EXPECT_NE(req.out.find("0 to run, 4 already finished"), std::string::npos) << req.out;
  EXPECT_NE(slurp(dir / "out/sweep.csv"), csv);
  EXPECT_NE(slurp(dir / "out/sweep.md").find("P_targ>=0.995"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(dir / "out/designs/d2/mdp.json"), stamp);
  // Other runs: every design's key changes, every design runs again.
  write(dir / "s.yaml", tiny_sweep("500", "301"));
  const CliResult runs = run_cli(cmd, dir.path());
  ASSERT_EQ(runs.exit_code, 0) << runs.err;
  EXPECT_NE(runs.out.find("4 to run, 0 already finished"), std::string::npos) << runs.out;
  // --force: everything again, the same results.
  const std::string csv301 = slurp(dir / "out/sweep.csv");
  std::vector<std::string> force = cmd;
  force.push_back("--force");
  const CliResult forced = run_cli(force, dir.path());
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.out.find("4 to run"), std::string::npos) << forced.out;
  EXPECT_EQ(slurp(dir / "out/sweep.csv"), csv301);
}

// A value inserted at the front of an axis renumbers every design after it: the finished ones
// are moved to their new ids, not run again, and the results are those of a fresh sweep.
TEST(SweepCli, FinishedDesignsFollowTheirNewIds) {
  ScratchDir dir;
  write(dir / "s.yaml", tiny_sweep());
  ASSERT_EQ(run_cli({"sweep", dir / "s.yaml", "-o", dir / "out", "-q", "--no-figures"}, dir.path()).exit_code, 0);
  const std::string mdp_d1 = slurp(dir / "out/designs/d1/mdp.json");  // on_power_w 4, boot 2
  std::string text = tiny_sweep();
  text.replace(text.find("[4, 8]"), 6, "[2, 4, 8]");
  write(dir / "s.yaml", text);
  const CliResult r = run_cli({"sweep", dir / "s.yaml", "-o", dir / "out", "-q", "--no-figures"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("kept 4 finished designs under their new ids: d1 -> d3, d2 -> d4, d3 -> d5, d4 -> d6"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 to run, 4 already finished"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir / "out/designs/d3/mdp.json"), mdp_d1);
  ASSERT_EQ(run_cli({"sweep", dir / "s.yaml", "-o", dir / "fresh", "-q", "--no-figures"}, dir.path()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "out/sweep.csv"), slurp(dir / "fresh/sweep.csv"));
  EXPECT_EQ(slurp(dir / "out/sweep.json"), slurp(dir / "fresh/sweep.json"));
  for (const std::string& name : list_tree(dir / "out/designs")) EXPECT_EQ(name.find(".adopted-"), std::string::npos) << name;
}

TEST(SweepCli, SameSummariesForAnyThreadCount) {
  ScratchDir dir;
  write(dir / "s.yaml", tiny_sweep());
  ASSERT_EQ(run_cli({"sweep", dir / "s.yaml", "-o", dir / "one", "-j", "1", "-q"}, dir.path()).exit_code, 0);
  ASSERT_EQ(run_cli({"sweep", dir / "s.yaml", "-o", dir / "two", "-j", "2", "--threads-per-design", "2", "-q"}, dir.path()).exit_code, 0);
  for (const char* f : {"sweep.csv", "sweep.json", "sweep.md", "figures/fronts.dat", "designs/d4/pareto.json"})
    EXPECT_EQ(slurp(dir / ("one/" + std::string(f))), slurp(dir / ("two/" + std::string(f)))) << f;
}

TEST(SweepCli, InterruptedSweepLosesNoFinishedDesignAndResumes) {
  ScratchDir dir;
  // Slower designs, one at a time, so that the interrupt falls while one is running.
  write(dir / "s.yaml", tiny_sweep("6000", "2000"));
  const std::string out = dir / "out";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(TRADEOFF_BINARY, TRADEOFF_BINARY, "sweep", (dir / "s.yaml").c_str(), "-o", out.c_str(), "-j", "1", "-q",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!fs::exists(out + "/designs/d1/sweep-design.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the next design
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(out + "/designs/d1/sweep-design.json"));
  EXPECT_FALSE(fs::exists(out + "/sweep.md"));
  EXPECT_FALSE(fs::exists(out + "/designs/d4/sweep-design.json"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().filename().string().rfind(".partial-", 0), std::string::npos);
  const CliResult resumed = run_cli({"sweep", dir / "s.yaml", "-o", out, "-j", "2", "-q"}, dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_EQ(resumed.out.find(" 0 already finished"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("4 of 4 designs done"), std::string::npos) << resumed.out;
  for (const std::string& name : list_tree(out)) EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
}

TEST(SweepCli, AFailingDesignIsReportedWithItsLogAndTheRestSummarised) {
  ScratchDir dir;
  write(dir / "s.yaml", "name: f\nbase: " + kSource +
                            "/scenarios/tiny.yaml\ndesigns:\n  - {id: ok, abstraction.particles: 300}\n"
                            "  - {id: huge, abstraction.particles: 4000000000}\nrun: {runs: 200, figures: false}\n");
  const CliResult r = run_cli({"sweep", dir / "s.yaml", "-o", dir / "out", "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("failed: huge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("logs/huge.log"), std::string::npos) << r.out;
  const auto csv = lines_of(slurp(dir / "out/sweep.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1].rfind("ok,300,done,yes,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("huge,4000000000,failed,", 0), 0u) << csv[2];
  EXPECT_NE(slurp(dir / "out/sweep.md").find("logs/huge.log"), std::string::npos);
  EXPECT_NE(slurp(dir / "out/logs/huge.log").find("memory cap"), std::string::npos);
}

TEST(SweepCli, BadSweepsAreRefusedBeforeAnythingRuns) {
  ScratchDir dir;
  write(dir / "bad.yaml", "base: " + kSource + "/scenarios/tiny.yaml\naxes:\n  localization_module.on_power_w: [4, -8]\n");
  const CliResult r = run_cli({"sweep", dir / "bad.yaml", "-o", dir / "out"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir / "bad.yaml:3: field 'localization_module.on_power_w': design d2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // An output directory holding something else is not taken over.
  write(dir / "s.yaml", tiny_sweep());
  fs::create_directories(dir / "other");
  write(dir / "other/report.md", "mine");
  const CliResult other = run_cli({"sweep", dir / "s.yaml", "-o", dir / "other"}, dir.path());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("no plan.json"), std::string::npos) << other.err;
  EXPECT_EQ(list_tree(dir / "other"), (std::set<std::string>{"report.md"}));
  const CliResult engine = run_cli({"sweep", dir / "s.yaml", "-o", dir / "o2", "--engine", "cloud"}, dir.path());
  EXPECT_EQ(engine.exit_code, 2);
  EXPECT_NE(engine.err.find("--engine"), std::string::npos);
  const CliResult collect = run_cli({"sweep", dir.path(), "--collect"}, dir.path());
  EXPECT_EQ(collect.exit_code, 2);
  EXPECT_NE(collect.err.find("plan.json"), std::string::npos) << collect.err;
  // Slurm asked for, no sbatch: an external failure naming the program, nothing half written.
  const CliResult slurm = run_cli({"sweep", dir / "s.yaml", "-o", dir / "o3", "--engine", "slurm", "--sbatch",
                                   dir / "no-such/sbatch", "-q"}, dir.path());
  EXPECT_EQ(slurm.exit_code, 3);
  EXPECT_NE(slurm.err.find("sbatch"), std::string::npos) << slurm.err;
  EXPECT_FALSE(fs::exists(dir / "o3/sweep.md"));
}

TEST(SweepCli, AThousandDesignsArePlannedAndCheckedWithoutRunning) {
  ScratchDir dir;
  write(dir / "big.yaml", "base: " + kSource +
                              "/scenarios/hardware-ipc.yaml\naxes:\n  localization_module.on_power_w: {from: 1, to: 10, step: 1}\n"
                              "  localization_module.boot_time_s: {from: 1, to: 10, step: 1}\n"
                              "  power.base_w: {from: 30, to: 48, step: 2}\n");
  const CliResult r = run_cli({"sweep", dir / "big.yaml", "--dry-run"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1000 designs planned and checked"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("d0999  localization_module.on_power_w = 10, localization_module.boot_time_s = 10, power.base_w = 46"),
            std::string::npos);
  EXPECT_EQ(list_tree(dir.path()), (std::set<std::string>{"big.yaml"}));
}

}  // namespace
}  // namespace tradeoff::testing
