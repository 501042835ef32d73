// locate_prism with stand-in launchers: the search order (option, environment, PATH), the
// version probe, and the messages for nothing found, the wrong program, garbage, a crash and a
// hang. The environment is saved and restored around each test.
#include "driver/prism_installation.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class SavedEnv {
 public:
  explicit SavedEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) value_ = v;
  }
  ~SavedEnv() {
    if (value_) {
      setenv(name_, value_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> value_;
};

class PrismInstallationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tradeoff-install-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "scratch");
    unsetenv("TRADEOFF_PRISM");
    unsetenv("TRADEOFF_PRISM_GAMES");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string launcher(const fs::path& where, const std::string& body) {
    fs::create_directories(where.parent_path());
    std::ofstream(where) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(where, fs::perms::owner_all);
    return where.string();
  }
  PrismLocateOptions options(const std::string& path = "") {
    PrismLocateOptions o;
    o.explicit_path = path;
    o.scratch_dir = (dir_ / "scratch").string();
    o.timeout_s = 5;
    return o;
  }

  SavedEnv path_{"PATH"}, prism_{"TRADEOFF_PRISM"}, games_{"TRADEOFF_PRISM_GAMES"};
  fs::path dir_;
};

const char* kPrismVersion = "echo 'PRISM version 4.10.2-dev'";
const char* kGamesVersion = "echo 'PRISM-games version 3.2.5-dev'";

TEST_F(PrismInstallationTest, ExplicitPathToLauncher) {
  auto exe = launcher(dir_ / "p" / "prism", kPrismVersion);
  PrismInstallation found = locate_prism(PrismProgram::prism, options(exe));
  EXPECT_EQ(found.executable, exe);
  EXPECT_EQ(found.version, "4.10.2-dev");
  EXPECT_EQ(found.found_by, "--prism");
  EXPECT_EQ(found.label(), "PRISM 4.10.2-dev");
}

TEST_F(PrismInstallationTest, InstallationOrCheckoutDirectory) {
  auto exe = launcher(dir_ / "checkout" / "prism" / "bin" / "prism", kGamesVersion);
  EXPECT_EQ(locate_prism(PrismProgram::prism_games, options((dir_ / "checkout").string()))
                .executable,
            exe);
  EXPECT_EQ(resolve_prism_path((dir_ / "checkout" / "prism").string()), exe);
  EXPECT_EQ(resolve_prism_path((dir_ / "nowhere").string()), "");
}

TEST_F(PrismInstallationTest, EnvironmentVariableThenPath) {
  auto games = launcher(dir_ / "g" / "prism", kGamesVersion);
  auto prism = launcher(dir_ / "bin" / "prism", kPrismVersion);
  setenv("TRADEOFF_PRISM_GAMES", games.c_str(), 1);
  setenv("PATH", (dir_ / "bin").c_str(), 1);
  PrismInstallation g = locate_prism(PrismProgram::prism_games, options());
  EXPECT_EQ(g.executable, games);
  EXPECT_EQ(g.found_by, "TRADEOFF_PRISM_GAMES");
  PrismInstallation p = locate_prism(PrismProgram::prism, options());
  EXPECT_EQ(p.executable, prism);
  EXPECT_EQ(p.found_by, "PATH");
  // The option wins over the variable.
  auto other = launcher(dir_ / "o" / "prism", kGamesVersion);
  EXPECT_EQ(locate_prism(PrismProgram::prism_games, options(other)).executable, other);
}

TEST_F(PrismInstallationTest, NothingFoundSaysHowToPointAtAnInstallation) {
  setenv("PATH", (dir_ / "empty").c_str(), 1);
  try {
    locate_prism(PrismProgram::prism_games, options());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("PRISM-games not found"));
    EXPECT_THAT(e.what(), HasSubstr("--prism-games PATH"));
    EXPECT_THAT(e.what(), HasSubstr("TRADEOFF_PRISM_GAMES=PATH"));
  }
  try {
    locate_prism(PrismProgram::prism, options((dir_ / "missing").string()));
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("from --prism"));
  }
}

TEST_F(PrismInstallationTest, WrongProgramIsRefused) {
  auto prism = launcher(dir_ / "bin" / "prism", kPrismVersion);
  setenv("PATH", (dir_ / "bin").c_str(), 1);
  try {
    locate_prism(PrismProgram::prism_games, options());
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is PRISM 4.10.2-dev, but PRISM-games is needed"));
  }
}

TEST_F(PrismInstallationTest, GarbageCrashAndHangAreReportedWithTheLog) {
  auto garbage = launcher(dir_ / "garbage" / "prism", "printf '\\001\\002 hello\\n'");
  try {
    locate_prism(PrismProgram::prism, options(garbage));
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not look like PRISM"));
    EXPECT_THAT(e.log_path(), HasSubstr("prism-version.log"));
  }
  auto crash = launcher(dir_ / "crash" / "prism", "echo 'Error: no java' >&2; exit 1");
  try {
    locate_prism(PrismProgram::prism, options(crash));
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("exit code 1"));
    EXPECT_FALSE(e.log_path().empty());
  }
  auto hang = launcher(dir_ / "hang" / "prism", "sleep 300");
  PrismLocateOptions quick = options(hang);
  quick.timeout_s = 0.3;
  try {
    locate_prism(PrismProgram::prism, quick);
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("timed out"));
  }
}

TEST_F(PrismInstallationTest, VersionOutputFormats) {
  EXPECT_EQ(parse_version_output("PRISM version 4.10.2-dev\n").version, "4.10.2-dev");
  auto games = parse_version_output("PRISM-games version 3.2.5-dev\n");
  EXPECT_EQ(games.program, "PRISM-games");
  auto banner = parse_version_output("PRISM\n=====\n\nVersion: 4.8.1\n");
  EXPECT_EQ(banner.program, "PRISM");
  EXPECT_EQ(banner.version, "4.8.1");
  EXPECT_TRUE(parse_version_output("hello").version.empty());
}

}  // namespace
}  // namespace tradeoff
