#include <gtest/gtest.h>

#include <filesystem>

#include "abstraction/mdp_json.h"
#include "cli_runner.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

class CliAbstract : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tradeoff-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string tiny_ = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";
};

TEST_F(CliAbstract, WritesTheMdpAndASummaryForTiny) {
  const auto out = (dir_ / "out").string();
  const auto r = run_cli({"abstract", tiny_, "-o", out, "--particles", "300", "--threads", "2"}, dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("states        24"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("particle-steps/s"), std::string::npos) << r.out;
  const TriangularMdp mdp = read_mdp_json((fs::path(out) / "mdp.json").string());
  EXPECT_EQ(mdp.waypoints(), 5);
  EXPECT_EQ(mdp.particles(), 300u);
  EXPECT_TRUE(r.err.empty()) << "no progress display when stderr is not a terminal: " << r.err;
}

TEST_F(CliAbstract, BadScenarioFailsWithFileLineAndNoOutput) {
  const auto bad = (dir_ / "bad.yaml").string();
  std::ofstream(bad) << "name: x\nmodel: tank\n";
  const auto out = (dir_ / "out").string();
  const auto r = run_cli({"abstract", bad, "-o", out}, dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2: field 'model'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fs::path(out) / "mdp.json"));
}

TEST_F(CliAbstract, MisuseOfTheCommandLineIsAnInputError) {
  auto r = run_cli({"abstract"}, dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("command line"), std::string::npos) << r.err;
  r = run_cli({"abstract", tiny_, "-o", (dir_ / "o").string(), "--particles", "many"}, dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"no-such-command"}, dir_.string());
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CliAbstract, RefusesToReuseAnOutputDirectoryOfAnotherScenario) {
  const auto out = (dir_ / "out").string();
  ASSERT_EQ(run_cli({"abstract", tiny_, "-o", out, "--particles", "50"}, dir_.string()).exit_code, 0);
  const auto other = (dir_ / "other.yaml").string();
  // Another scenario: another name (the same name edited is the same scenario, accepted).
  std::string text = testing::slurp(tiny_);
  text.replace(text.find("name: tiny"), 10, "name: other");
  std::ofstream(other) << text;
  auto r = run_cli({"abstract", other, "-o", out, "--particles", "50"}, dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  r = run_cli({"abstract", other, "-o", out, "--particles", "50", "--force"}, dir_.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace tradeoff
