// run_prism and the solver entry points with stand-in `prism` launchers (shell scripts written
// by the test) that replay real PRISM output or misbehave: exit non-zero, print an `Error:` line
// and exit 0 (as PRISM does), print garbage, hang past the timeout, run out of memory, crash
// with a Java exception. Each case must be an ExternalError (or InputError for unparsable
// output) whose message names the log, with no process left behind.
#include "driver/prism_run.h"

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "driver/prism_solver.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class PrismRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tradeoff-run-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.timeout_s = 10;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A launcher that answers -version like PRISM and runs `body` otherwise.
  PrismInstallation stand_in(const std::string& body,
                             PrismProgram program = PrismProgram::prism) {
    fs::path exe = dir_ / "bin" / "prism";
    fs::create_directories(exe.parent_path());
    std::ofstream(exe) << "#!/bin/sh\nif [ \"$1\" = -version ]; then echo '"
                       << program_name(program) << " version 9.9-test'; exit 0; fi\n"
                       << body << "\n";
    fs::permissions(exe, fs::perms::owner_all);
    PrismInstallation inst;
    inst.program = program;
    inst.executable = exe.string();
    inst.version = "9.9-test";
    return inst;
  }
  // A launcher that prints the content of a committed real log.
  PrismInstallation replaying(const std::string& fixture_path, const std::string& extra = "",
                              PrismProgram program = PrismProgram::prism) {
    return stand_in("cat '" + fixture_path + "'\n" + extra, program);
  }
  std::string run_dir() { return prepare_run_directory(dir_.string(), "run"); }
  static bool no_unreaped_children() {
    return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD;
  }

  fs::path dir_;
  PrismOptions options_;
};

TEST_F(PrismRunTest, SuccessfulRunKeepsTheWholeLog) {
  auto inst = replaying(test::prism_fixture("out_p1.log"));
  PrismRun run = run_prism(inst, run_dir(), {"model.prism"}, options_);
  EXPECT_EQ(run.log.version, "4.10.2-dev");
  EXPECT_EQ(test::slurp(run.log_path), test::slurp(test::prism_fixture("out_p1.log")));
  EXPECT_EQ(fs::path(run.log_path).filename(), "prism.log");
}

TEST_F(PrismRunTest, ArgumentsAndJavaMemoryArePassedThrough) {
  auto inst = stand_in("printf '%s\\n' \"$@\" > args.txt; cat '" +
                       test::prism_fixture("out_p1.log") + "'");
  options_.java_max_mem = "2g";
  options_.extra_args = {"-epsilon", "1e-8"};
  PrismRun run = run_prism(inst, run_dir(), {"model.prism", "-pf", "multi(R{\"e\"}min=? [ C ])"},
                           options_);
  EXPECT_EQ(test::slurp((fs::path(run.run_dir) / "args.txt").string()),
            "model.prism\n-pf\nmulti(R{\"e\"}min=? [ C ])\n-javamaxmem\n2g\n-epsilon\n1e-8\n");
}

TEST_F(PrismRunTest, ErrorLineWithExitZeroIsAnError) {
  auto inst = replaying(test::prism_fixture("out_p4.log"));
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reported an error at line 91 of its log: Pareto curve "
                                    "generation is currently only supported for 2 objectives."));
    EXPECT_THAT(e.what(), HasSubstr("(log: "));
    EXPECT_THAT(e.log_path(), HasSubstr("prism.log"));
  }
}

TEST_F(PrismRunTest, RealUnknownSwitchLogIsAnError) {
  auto inst = replaying(test::prism_fixture("tiny-scenario/unknown_switch.log"), "exit 1");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Unknown switch -nosuchswitch"));
  }
}

TEST_F(PrismRunTest, NonZeroExitWithoutErrorLine) {
  auto inst = stand_in("echo 'PRISM'; echo 'Version: 4.10.2-dev'; exit 7");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("failed: exit code 7"));
    EXPECT_FALSE(e.log_path().empty());
  }
}

TEST_F(PrismRunTest, GarbageOutputHasNoBanner) {
  auto inst = stand_in("head -c 300 /dev/urandom | tr -d 'EW'; echo");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no PRISM banner"));
  }
}

TEST_F(PrismRunTest, HangPastTheTimeoutKillsTheGroup) {
  auto inst = stand_in("echo PRISM; sleep 300 & sleep 300");
  options_.timeout_s = 0.3;
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("timed out after 0.3 s"));
    EXPECT_THAT(test::slurp(e.log_path()), HasSubstr("PRISM"));
  }
  EXPECT_TRUE(no_unreaped_children());
}

TEST_F(PrismRunTest, RealOutOfMemoryLog) {
  auto inst = replaying(test::prism_fixture("tiny-scenario/oom_javamaxmem_3m.log"), "exit 1");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ran out of memory (exit code 1)"));
  }
}

TEST_F(PrismRunTest, RealJvmStartFailureLogGivesTheReasonAndTheLog) {
  auto inst = replaying(test::prism_fixture("tiny-scenario/jvm_javamaxmem_1m.log"), "exit 1");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Java virtual machine did not start: Too small maximum heap (line 2 of its log; "
                                    "exit code 1)"));
    EXPECT_THAT(e.what(), HasSubstr("--prism-javamaxmem"));
    EXPECT_THAT(e.log_path(), HasSubstr("prism.log"));
  }
}

TEST_F(PrismRunTest, JavaExceptionIsACrash) {
  auto inst = stand_in(
      "echo PRISM; echo =====; echo; echo 'Version: 4.10.2-dev'; "
      "echo 'Exception in thread \"main\" java.lang.NullPointerException'; exit 1");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("crashed at line 5"));
  }
}

TEST_F(PrismRunTest, KilledBySignal) {
  auto inst = stand_in("kill -KILL $$");
  try {
    run_prism(inst, run_dir(), {}, options_);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("killed by signal 9"));
  }
}

TEST_F(PrismRunTest, RunDirectoryIsEmptiedAndNamesAreChecked) {
  std::string dir = run_dir();
  std::ofstream(fs::path(dir) / "stale.txt") << "old";
  EXPECT_EQ(run_dir(), dir);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "stale.txt"));
  EXPECT_EQ(fs::path(dir).parent_path().filename(), "prism");
  EXPECT_THROW(prepare_run_directory(dir_.string(), "../escape"), std::invalid_argument);
  EXPECT_THROW(prepare_run_directory(dir_.string(), ""), std::invalid_argument);
}

TEST_F(PrismRunTest, OptionsAreValidatedTogether) {
  PrismOptions bad;
  bad.timeout_s = 0;
  bad.java_max_mem = "lots";
  auto problems = validate(bad);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_THAT(problems[0], HasSubstr("--prism-timeout"));
  EXPECT_THAT(problems[1], HasSubstr("--prism-javamaxmem"));
  PrismOptions good;
  good.java_max_mem = "512m";
  EXPECT_TRUE(validate(good).empty());
}

// The Pareto entry point on a stand-in replaying the real PRISM-games log of the tiny model:
// vertices in property order, rays, and the solver recorded from the banner.
TEST_F(PrismRunTest, GamesParetoFromReplayedLog) {
  stand_in("cat '" + test::games_fixture("outg_p1_pareto_eps0.log") + "'",
           PrismProgram::prism_games);
  options_.prism_games_path = (dir_ / "bin" / "prism").string();
  TriangularMdp mdp(1, 1);  // any MDP: the stand-in ignores the model
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    if (mdp.state(s).kind == StateKind::decision && mdp.state(s).i == 1) {
      mdp.state(s).choices.push_back(Choice{Action::end, {{mdp.targ(), 1, 1.0}}});
    } else if (mdp.state(s).kind == StateKind::decision) {
      mdp.state(s).choices.push_back(Choice{Action::on, {{mdp.decision_state(1, 1), 1, 1.0}}});
      mdp.state(s).choices.push_back(Choice{Action::off, {{mdp.decision_state(1, 0), 1, 1.0}}});
    } else {
      mdp.state(s).choices.push_back(Choice{Action::stay, {{s, 1, 1.0}}});
    }
  }
  PrismParetoResult r = prism_games_pareto(
      mdp, {Objective::e_energy, Objective::p_targ, Objective::p_coll}, options_, dir_.string());
  EXPECT_EQ(r.solver, "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)");
  ASSERT_EQ(r.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(r.vertices[0].energy_j, 5.0);
  EXPECT_DOUBLE_EQ(r.vertices[0].p_targ, 0.98);
  EXPECT_DOUBLE_EQ(r.vertices[0].p_coll, 0.02);
  EXPECT_EQ(r.rays.size(), 3u);
  EXPECT_TRUE(fs::exists(fs::path(r.run_dir) / "model-games.prism"));
  // Two objectives asked, three in the answer: refused, naming the log.
  try {
    prism_games_pareto(mdp, {Objective::e_energy, Objective::p_targ}, options_, dir_.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("3 values for 2 objectives"));
    EXPECT_THAT(e.file(), HasSubstr("prism.log"));
  }
}

TEST_F(PrismRunTest, WrongProgramForParetoIsRefused) {
  stand_in("exit 0", PrismProgram::prism);
  options_.prism_games_path = (dir_ / "bin" / "prism").string();
  try {
    prism_games_pareto(TriangularMdp(1, 1), {Objective::e_energy, Objective::p_targ}, options_,
                       dir_.string());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("but PRISM-games is needed"));
  }
}

}  // namespace
}  // namespace tradeoff
