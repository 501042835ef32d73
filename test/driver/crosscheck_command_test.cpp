// `tradeoff crosscheck` end to end (the real executable, run through run_process): exit codes
// and messages when PRISM is missing or misconfigured, and — when the real programs are found
// through TRADEOFF_PRISM / TRADEOFF_PRISM_GAMES — agreement on the exported tiny scenario.
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "driver/prism_installation.h"
#include "driver/process_runner.h"
#include "test/driver/prism_fixture.h"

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

TEST_F(CrosscheckCommand, RealProgramsAgreeOnTheTinyScenario) {
  for (PrismProgram p : {PrismProgram::prism, PrismProgram::prism_games}) {
    try {
      PrismLocateOptions o;
      o.scratch_dir = (out_ / "probe").string();
      locate_prism(p, o);
    } catch (const ExternalError& e) {
      GTEST_SKIP() << program_name(p) << " is not installed here, so the end-to-end crosscheck "
                   << "is skipped (set " << program_environment(p) << "): " << e.what();
    }
  }
  EXPECT_EQ(run({out_.string()}), 0) << output_;
  EXPECT_THAT(output_, HasSubstr("front: agrees"));
  EXPECT_THAT(output_, HasSubstr("the solvers agree within the stated tolerances"));
  EXPECT_TRUE(fs::exists(out_ / "prism" / "crosscheck.txt"));
  EXPECT_TRUE(fs::exists(out_ / "prism" / "games-pareto-P_targ-P_coll-E_energy" / "prism.log"));
}

}  // namespace
}  // namespace tradeoff
