// `tradeoff schedule` with strategies from PRISM (cli/schedule_prism.h). With a stand-in `prism`
// that replays the real LP run of the exported tiny scenario but hands back an adversary whose
// randomized choice is truncated to 6 digits (0.559999 / 0.440001 instead of 0.56 / 0.44), the
// strategy misses P_targ >= 0.9957 by about 7.5e-9: the miss is reported with its margin and kept
// (exit 0), or replaced by the exact LP's schedule with --repair. --from-adversary reads the real
// files; and with the real PRISM, its schedule and the embedded one differ only where the
// schedule goes (off-path rows follow one rule).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "abstraction/mdp_builder.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "cli_runner.h"
#include "common/input_error.h"
#include "driver/prism_installation.h"
#include "solver/constraint_check.h"
#include "solver/off_path.h"
#include "solver/schedule.h"
#include "test/external_programs.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run_cli;

std::string fixture(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/test/data/prism/prism-4.10.2-dev/tiny-scenario/" + name;
}

class SchedulePrism : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tradeoff-schedule-prism-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
    fs::copy_file(fixture("mdp.json"), dir_ / "out" / "mdp.json");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // A `prism` that answers -version and otherwise writes `adversary` and the real states file
  // into its working directory and prints the real log of that run.
  std::string stand_in(const std::string& adversary_text) {
    const fs::path adv = dir_ / "adversary-given.tra", exe = dir_ / "bin" / "prism";
    std::ofstream(adv) << adversary_text;
    fs::create_directories(exe.parent_path());
    std::ofstream(exe) << "#!/bin/sh\nif [ \"$1\" = -version ]; then echo 'PRISM version 4.10.2-dev'; exit 0; fi\n"
                       << "cp '" << adv.string() << "' adversary.tra\ncp '" << fixture("lp_min_energy_states.sta")
                       << "' states.sta\ncat '" << fixture("lp_min_energy.log") << "'\n";
    fs::permissions(exe, fs::perms::owner_all);
    return exe.string();
  }
  static std::string truncated() {
    std::string text = testing::slurp(fixture("lp_min_energy_adversary.tra"));
    text = std::regex_replace(text, std::regex("\n0 1 0.44 off\n0 2 0.56 on\n"), "\n0 1 0.440001 off\n0 2 0.559999 on\n");
    return text;
  }
  testing::CliResult schedule(std::vector<std::string> extra) {
    std::vector<std::string> args = {"schedule", (dir_ / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args, dir_.string());
  }
  const std::vector<std::string> query_ = {"--minimize", "E_energy", "--subject-to", "P_targ>=0.9957,P_coll<=0.0085"};
  fs::path dir_;
  TriangularMdp mdp_ = read_mdp_json(fixture("mdp.json"));
};

TEST_F(SchedulePrism, AStrategyMissingAConstraintByRoundingIsReportedWithItsMarginAndKept) {
  std::vector<std::string> args = {"--solver", "prism", "--prism", stand_in(truncated())};
  args.insert(args.end(), query_.begin(), query_.end());
  const auto r = schedule(args);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The margin, recomputed from the file written: the schedule as PRISM gave it.
  const Schedule written = read_schedule_csv((dir_ / "out" / "schedule.csv").string());
  EXPECT_NEAR(written.probability(0, 0, Action::on), 0.559999, 1e-12);
  const ObjectiveValues v = evaluate_schedule(mdp_, written);
  ASSERT_LT(v.p_targ, 0.9957 - 1e-9);  // the truncation really misses it
  EXPECT_LE(v.p_coll, 0.0085);
  EXPECT_THAT(r.err, HasSubstr("warning: PRISM's strategy, evaluated on our MDP, misses a constraint: " +
                               miss_text({{Objective::p_targ, Relation::at_least, 0.9957}, v.p_targ, 0.9957 - v.p_targ})));
  EXPECT_EQ(r.err.find("P_coll>="), std::string::npos);
  EXPECT_THAT(r.err, HasSubstr("--repair"));
  EXPECT_THAT(testing::slurp((dir_ / "out" / "schedule.csv").string()), HasSubstr("# check: evaluated on the MDP it misses P_targ>=0.9957 by"));
}

TEST_F(SchedulePrism, RepairWritesTheExactLpsScheduleInstead) {
  std::vector<std::string> args = {"--solver", "prism", "--prism", stand_in(truncated()), "--repair"};
  args.insert(args.end(), query_.begin(), query_.end());
  const auto r = schedule(args);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("repaired: writing the embedded exact LP's schedule"));
  const std::string csv = testing::slurp((dir_ / "out" / "schedule.csv").string());
  EXPECT_THAT(csv, HasSubstr("# solver: embedded LP, repairing PRISM 4.10.2-dev's -lp strategy"));
  const ObjectiveValues v = evaluate_schedule(mdp_, read_schedule_csv((dir_ / "out" / "schedule.csv").string()));
  EXPECT_TRUE(missed_constraints({{Objective::p_targ, Relation::at_least, 0.9957},
                                  {Objective::p_coll, Relation::at_most, 0.0085}},
                                 v)
                  .empty())
      << v.p_targ << " " << v.p_coll;
  EXPECT_NEAR(v.energy_j, 1068.779809999956, 1e-6);
}

TEST_F(SchedulePrism, AStrategyMeetingItsConstraintsGetsNoWarning) {
  std::vector<std::string> args = {"--solver", "prism", "--prism",
                                   stand_in(testing::slurp(fixture("lp_min_energy_adversary.tra"))), "--repair"};
  args.insert(args.end(), query_.begin(), query_.end());
  const auto r = schedule(args);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("repaired"), std::string::npos) << r.out;
  EXPECT_THAT(testing::slurp((dir_ / "out" / "schedule.csv").string()), HasSubstr("# solver: PRISM 4.10.2-dev, -lp"));
}

TEST_F(SchedulePrism, FromAdversaryWritesTheScheduleOfTheRealLpRun) {
  const std::string out = (dir_ / "adv.csv").string();
  const auto r = schedule({"--from-adversary", fixture("lp_min_energy_adversary.tra"), "--adversary-states",
                           fixture("lp_min_energy_states.sta"), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("E_energy      1068.77981"));
  EXPECT_THAT(r.out, HasSubstr("wrote " + out));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "schedule.csv"));  // -o is honoured
  // The same schedule the driver makes of that run with --solver prism (replayed).
  std::vector<std::string> args = {"--solver", "prism", "--prism",
                                   stand_in(testing::slurp(fixture("lp_min_energy_adversary.tra")))};
  args.insert(args.end(), query_.begin(), query_.end());
  ASSERT_EQ(schedule(args).exit_code, 0);
  auto rows = [](const std::string& path) {
    const std::string text = testing::slurp(path);
    return text.substr(text.find("i,j,on,off,sbo,end"));
  };
  EXPECT_EQ(rows(out), rows((dir_ / "out" / "schedule.csv").string()));
}

TEST_F(SchedulePrism, FromAdversaryRefusesWhatDoesNotFitAndWritesNothing) {
  auto refused = [&](std::vector<std::string> args, const std::string& file, const std::string& what) {
    const auto r = schedule(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(file)) << r.err;
    EXPECT_THAT(r.err, HasSubstr(what)) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "schedule.csv"));
  };
  // Without the states file the real run's indices are shifted after FREE (line 16: COLL -> SINK).
  refused({"--from-adversary", fixture("lp_min_energy_adversary.tra")}, "lp_min_energy_adversary.tra:16",
          "--adversary-states");
  refused({"--from-adversary", fixture("mdp.json")}, "mdp.json:1", "-exportadv");
  refused({"--from-adversary", (dir_ / "missing.tra").string()}, "missing.tra", "");
  refused({"--from-adversary", fixture("lp_min_energy_adversary.tra"), "--solver", "prism"}, "--solver", "");
  refused({"--adversary-states", fixture("lp_min_energy_states.sta"), "--sigma", "on"}, "--adversary-states",
          "goes with --from-adversary");
  refused({"--repair", "--sigma", "on"}, "--repair", "goes with --solver prism");
}

// After `pareto --solver prism-games`, pareto.json holds PRISM-games' vertices, without schedules:
// --vertex and --mix are refused, naming the file and the way out; the embedded front works.
TEST_F(SchedulePrism, VertexOfAPrismGamesFrontIsRefused) {
  std::ofstream(dir_ / "out" / "pareto.json")
      << R"j({"solver": "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)", "objectives": ["P_targ", "P_coll", "E_energy"],
             "vertices": [{"values": {"P_targ": 0.9957}, "schedule": null}]})j";
  for (const char* mode : {"--vertex", "--mix"}) {
    const auto r = schedule({mode, std::string(mode) == "--vertex" ? "1" : "1:1"});
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr("pareto.json"));
    EXPECT_THAT(r.err, HasSubstr("PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)'s, whose vertices have no schedules"));
    EXPECT_THAT(r.err, HasSubstr(std::string(mode) + " has none to write"));
    EXPECT_FALSE(fs::exists(dir_ / "out" / "schedule.csv"));
  }
  ASSERT_EQ(run_cli({"pareto", (dir_ / "out").string(), "-q"}, dir_.string()).exit_code, 0);  // the embedded front
  EXPECT_EQ(schedule({"--vertex", "1"}).exit_code, 0);
}

// Why the real PRISM cannot run here ("" when it can).
std::string prism_missing(const fs::path& scratch) {
  try {
    PrismLocateOptions o;
    o.scratch_dir = scratch.string();
    locate_prism(PrismProgram::prism, o);
    return "";
  } catch (const ExternalError& e) {
    return e.what();
  }
}

// Abstracts a shipped scenario at 500 particles per belief into dir/NAME.
fs::path abstract_small(const fs::path& dir, const std::string& name) {
  const fs::path out = dir / name;
  const auto r = run_cli({"abstract", std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml", "-o",
                          out.string(), "--particles", "500", "-q"},
                         dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

// The real PRISM against the embedded LP on hardware-ipc at 500 particles (without the off-path
// rule 12 rows differ there: rows PRISM's adversary has no line for took their first choice, the
// LP's kept whatever it left where nothing flows): every row the two schedules do not both reach
// is written the same.
TEST_F(SchedulePrism, RealPrismAndEmbeddedScheduleDifferOnlyOnTheirPath) {
  if (const std::string why = prism_missing(dir_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("PRISM is not installed here (set TRADEOFF_PRISM): " << why);
  const fs::path out = abstract_small(dir_, "hardware-ipc");
  const std::vector<std::string> q = {"--minimize", "E_energy", "--subject-to", "P_targ>=0.99,P_coll<=0.01"};
  std::vector<std::string> a = {"schedule", out.string(), "-o", (dir_ / "embedded.csv").string()};
  a.insert(a.end(), q.begin(), q.end());
  ASSERT_EQ(run_cli(a, dir_.string()).exit_code, 0);
  std::vector<std::string> b = {"schedule", out.string(), "--solver", "prism", "-o", (dir_ / "prism.csv").string()};
  b.insert(b.end(), q.begin(), q.end());
  const auto r = run_cli(b, dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const TriangularMdp mdp = read_mdp_json((out / "mdp.json").string());
  const Schedule e = read_schedule_csv((dir_ / "embedded.csv").string());
  const Schedule p = read_schedule_csv((dir_ / "prism.csv").string());
  const auto on_e = states_reached(mdp, policy_from_schedule(mdp, e));
  const auto on_p = states_reached(mdp, policy_from_schedule(mdp, p));
  int off_path = 0, differing = 0;
  for (int i = 0; i <= mdp.waypoints(); ++i)
    for (int j = 0; j <= i; ++j) {
      const StateId s = mdp.decision_state(i, j);
      differing += e.distribution(i, j) != p.distribution(i, j);
      if (on_e[s] && on_p[s]) continue;
      ++off_path;
      EXPECT_EQ(e.distribution(i, j), p.distribution(i, j)) << "s_" << i << "^" << j;
    }
  EXPECT_GT(off_path, 100);
  EXPECT_LE(differing, 2) << "only randomized rows on the path may differ (PRISM's 6 digits)";
}

// unicycle-open at 500 particles: the real PRISM's strategy for P_targ >= 0.99 evaluates to
// about 0.9899999948 on our MDP (its adversary file has 6 digits); said, and repaired on request.
TEST_F(SchedulePrism, RealPrismsRoundingMissIsReportedAndRepaired) {
  if (const std::string why = prism_missing(dir_ / "probe"); !why.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("PRISM is not installed here (set TRADEOFF_PRISM): " << why);
  const fs::path out = abstract_small(dir_, "unicycle-open");
  const TriangularMdp mdp = read_mdp_json((out / "mdp.json").string());
  const std::vector<Constraint> bounds = {{Objective::p_targ, Relation::at_least, 0.99},
                                          {Objective::p_coll, Relation::at_most, 0.01}};
  std::vector<std::string> args = {"schedule",   out.string(), "--solver", "prism", "--minimize", "E_energy",
                                   "--subject-to", "P_targ>=0.99,P_coll<=0.01"};
  const auto kept = run_cli(args, dir_.string());
  ASSERT_EQ(kept.exit_code, 0) << kept.out << kept.err;
  const auto misses = missed_constraints(bounds, evaluate_schedule(mdp, read_schedule_csv((out / "schedule.csv").string())));
  ASSERT_FALSE(misses.empty()) << "PRISM's strategy meets the bounds here now; pick another case";
  for (const ConstraintMiss& m : misses) EXPECT_THAT(kept.err, HasSubstr(miss_text(m)));
  args.push_back("--repair");
  const auto repaired = run_cli(args, dir_.string());
  ASSERT_EQ(repaired.exit_code, 0) << repaired.out << repaired.err;
  EXPECT_THAT(repaired.out, HasSubstr("repaired"));
  EXPECT_TRUE(missed_constraints(bounds, evaluate_schedule(mdp, read_schedule_csv((out / "schedule.csv").string()))).empty());
}

}  // namespace
}  // namespace tradeoff
