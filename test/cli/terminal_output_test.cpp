// What the commands print (docs/outputs.md, "On the terminal"): --quiet keeps only warnings, the
// verdict and what was written; warnings for on-law timeouts, a window that cannot prune and a
// route every schedule collides on reach stderr (also under --quiet) and run's report.md; and
// `simulate` after `run` leaves run's validation as report.md shows it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::slurp;

class TerminalOutput : public ::testing::Test {
 protected:
  // tiny.yaml with `from` replaced by `to` (which must occur), written into the test's folder.
  std::string tiny_variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = slurp(tiny_);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = scratch_ / (name + ".yaml");
    std::ofstream(path) << text;
    return path;
  }
  std::string out(const std::string& name) const { return scratch_ / name; }

  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  }

  testing::ScratchDir scratch_;
  const fs::path dir_{scratch_.path()};
  const std::string tiny_ = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";
  const std::string open_ = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/unicycle-open.yaml";
};

TEST_F(TerminalOutput, QuietAbstractSaysOnlyWhatItWrote) {
  const auto loud = run_cli({"abstract", tiny_, "-o", out("loud"), "-N", "100"}, dir_.string());
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.out.find("states        24"), std::string::npos) << loud.out;
  const auto quiet = run_cli({"abstract", tiny_, "-o", out("quiet"), "-N", "100", "-q"}, dir_.string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "wrote " + out("quiet") + "/mdp.json\n");
  EXPECT_EQ(quiet.err, "");
}

TEST_F(TerminalOutput, QuietDropsNotesButNotTheFiles) {
  // unicycle-open's 381 states are too many for model.dot: a note, which --quiet drops.
  const auto loud = run_cli({"export", open_, "-o", out("loud"), "-N", "20"}, dir_.string());
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("note: "), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("model.dot"), std::string::npos) << loud.err;
  EXPECT_EQ(loud.out.find("note:"), std::string::npos) << "notes go to stderr: " << loud.out;
  const auto quiet = run_cli({"export", open_, "-o", out("quiet"), "-N", "20", "-q"}, dir_.string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_TRUE(fs::exists(fs::path(out("quiet")) / "model.prism"));
  for (const std::string& l : lines(quiet.out)) EXPECT_EQ(l.rfind("wrote ", 0), 0u) << l;
}

TEST_F(TerminalOutput, QuietRunPrintsTheVerdictAndTheReport) {
  const auto r = run_cli({"run", tiny_, "-o", out("run"), "-N", "100", "-R", "20", "--no-figures", "-q"}, dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto l = lines(r.out);
  ASSERT_EQ(l.size(), 2u) << r.out;
  EXPECT_NE(l[0].find("predicted values inconsistent with the closed loop"), std::string::npos) << l[0];
  EXPECT_EQ(l[1], "wrote " + out("run") + "/report.md");
  EXPECT_EQ(r.err, "");
}

TEST_F(TerminalOutput, OnLawTimeoutsAreAWarningEvenWhenQuiet) {
  // The nominal filter converges to Q exactly, each particle's own filter only nearly: with so
  // tight an eps_var the particles' on-laws end at the timeout.
  const std::string sc = tiny_variant("tight", "eps_var: 1.0e-4\n  timeout_s: 60", "eps_var: 1.0e-9\n  timeout_s: 20");
  const auto a = run_cli({"abstract", sc, "-o", out("a"), "-N", "50", "-q"}, dir_.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("warning: "), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("controller.timeout_s (20 s)"), std::string::npos) << a.err;
  const auto r = run_cli({"run", sc, "-o", out("r"), "-N", "50", "-R", "10", "--no-figures", "-q"}, dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("did not trigger"), std::string::npos) << r.err;
  const std::string report = slurp(out("r") + "/report.md");
  EXPECT_NE(report.find("> **Warning:**"), std::string::npos) << report.substr(0, 600);
  EXPECT_NE(report.find("did not trigger"), std::string::npos);
  // The same scenario with the shipped trigger has no timeouts and no warning.
  const auto ok = run_cli({"run", tiny_, "-o", out("ok"), "-N", "50", "-R", "10", "--no-figures", "-q"}, dir_.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  EXPECT_EQ(slurp(out("ok") + "/report.md").find("Warning"), std::string::npos);
}

TEST_F(TerminalOutput, AnAutomaticWindowThatCannotPruneIsAWarning) {
  const std::string sc = tiny_variant("auto", "abstraction: {particles: 2000, seed: 1}",
                                      "abstraction: {particles: 2000, seed: 1, window: auto}");
  // epsilon 1e-3 of 500 particles is half a particle: nothing can be pruned.
  const auto few = run_cli({"abstract", sc, "-o", out("few"), "-N", "500", "-q"}, dir_.string());
  ASSERT_EQ(few.exit_code, 0) << few.err;
  EXPECT_NE(few.err.find("warning: window auto prunes nothing at 500 particles"), std::string::npos) << few.err;
  // At 2000 particles it is two, and the window can act.
  const auto many = run_cli({"abstract", sc, "-o", out("many"), "-N", "2000", "-q"}, dir_.string());
  ASSERT_EQ(many.exit_code, 0) << many.err;
  EXPECT_EQ(many.err.find("window auto"), std::string::npos) << many.err;
  // --window-epsilon decides as the scenario's epsilon does.
  const auto eps = run_cli({"abstract", sc, "-o", out("eps"), "-N", "500", "--window-epsilon", "0.01", "-q"}, dir_.string());
  ASSERT_EQ(eps.exit_code, 0) << eps.err;
  EXPECT_EQ(eps.err.find("window auto"), std::string::npos) << eps.err;
}

TEST_F(TerminalOutput, ARouteThroughAWallIsAWarningNamingItsSegment) {
  // A wall across the straight line from waypoint 3 (4, 3) to waypoint 4 (5, 3.6); every
  // waypoint stays free, so the loader accepts the route.
  const std::string sc = tiny_variant("wall", "  target:",
                                      "    - name: wall\n      polygon: [[4.4, 2.5], [4.6, 2.5], [4.6, 4.5], [4.4, 4.5]]\n"
                                      "  target:");
  const auto a = run_cli({"abstract", sc, "-o", out("a"), "-N", "100", "-q"}, dir_.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("warning: every schedule collides with probability 1: no particle gets past waypoint 3 "
                       "(trajectory.waypoints[2]), and all collide on the way to waypoint 4 (trajectory.waypoints[3]): "
                       "the straight line between them crosses obstacle 'wall'"),
            std::string::npos)
      << a.err;
  // tiny itself is drivable.
  const auto ok = run_cli({"abstract", tiny_, "-o", out("ok"), "-N", "100", "-q"}, dir_.string());
  EXPECT_EQ(ok.err.find("collides with probability 1"), std::string::npos) << ok.err;
}

TEST_F(TerminalOutput, SimulateAfterRunLeavesRunsValidationAsTheReportShowsIt) {
  const std::string o = out("run");
  ASSERT_EQ(run_cli({"run", tiny_, "-o", o, "-N", "100", "-R", "20", "--no-figures", "-q"}, dir_.string()).exit_code, 0);
  const std::string before = slurp(o + "/validation.json");
  const std::string sched = scratch_ / "again.csv";
  fs::copy_file(o + "/schedules/sigma_off.csv", sched);
  const auto s = run_cli({"simulate", o, "--schedule", sched, "-R", "30"}, dir_.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(slurp(o + "/validation.json"), before);
  EXPECT_NE(s.out.find("wrote " + o + "/simulate/validation.json"), std::string::npos) << s.out;
  EXPECT_NE(s.err.find("note: "), std::string::npos) << s.err;
  const std::string mine = slurp(o + "/simulate/validation.json");
  EXPECT_NE(mine.find("\"name\": \"again\""), std::string::npos);
  EXPECT_TRUE(fs::exists(o + "/simulate/trajectories/again.dat"));
  // -o OUT writes over run's on purpose.
  const auto over = run_cli({"simulate", o, "--schedule", sched, "-R", "30", "-o", o, "-q"}, dir_.string());
  ASSERT_EQ(over.exit_code, 0) << over.err;
  EXPECT_NE(slurp(o + "/validation.json").find("\"name\": \"again\""), std::string::npos);
}

TEST_F(TerminalOutput, SimulateAfterAbstractWritesIntoOut) {
  const std::string o = out("pipe");
  ASSERT_EQ(run_cli({"abstract", tiny_, "-o", o, "-N", "100", "-q"}, dir_.string()).exit_code, 0);
  ASSERT_EQ(run_cli({"schedule", o, "--vertex", "1", "-o", o + "/v1.csv"}, dir_.string()).exit_code, 0);
  const auto s = run_cli({"simulate", o, "--schedule", o + "/v1.csv", "--scenario", tiny_, "-R", "20", "-q"},
                         dir_.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(fs::exists(o + "/validation.json"));
  EXPECT_FALSE(fs::exists(o + "/simulate"));
}

}  // namespace
}  // namespace tradeoff
