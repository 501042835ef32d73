// parse_prism_log on real logs: banner, Error/Warning/Result lines (with their line numbers,
// checked against the files), and crash/out-of-memory signs.
#include "driver/prism_log.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "driver/prism_explicit_files.h"
#include "test/driver/prism_fixture.h"

namespace tradeoff {
namespace {

using test::games_fixture;
using test::prism_fixture;
using test::slurp;

TEST(PrismLog, ReadsBannerOfPrism) {
  PrismLog log = read_prism_log(prism_fixture("out_p1.log"));
  EXPECT_EQ(log.program, "PRISM");
  EXPECT_EQ(log.version, "4.10.2-dev");
  EXPECT_EQ(log.program_and_version(), "PRISM 4.10.2-dev");
  EXPECT_TRUE(log.errors.empty());
  EXPECT_TRUE(log.warnings.empty());
  ASSERT_EQ(log.results.size(), 1u);
  EXPECT_EQ(log.results[0].text, "3.5077255871446225");
  EXPECT_EQ(log.results[0].line, 110);
  EXPECT_FALSE(log.out_of_memory);
}

TEST(PrismLog, ReadsBannerOfPrismGamesWithBaseVersion) {
  PrismLog log = read_prism_log(games_fixture("outg_p1_pareto_eps0.log"));
  EXPECT_EQ(log.program, "PRISM-games");
  EXPECT_EQ(log.version, "3.2.5-dev");
  EXPECT_EQ(log.version_line, "3.2.5-dev (based on PRISM 4.10.2-dev)");
  EXPECT_EQ(log.program_and_version(), "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)");
  ASSERT_EQ(log.results.size(), 1u);
  EXPECT_EQ(log.results[0].text.rfind("[Lexplicit.Pareto;@", 0), 0u);
}

TEST(PrismLog, FindsErrorLineOfUnsupportedQuery) {
  PrismLog log = read_prism_log(prism_fixture("out_p4.log"));
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_EQ(log.errors[0].line, 91);
  EXPECT_EQ(log.errors[0].text, "Pareto curve generation is currently only supported for 2 objectives.");
  EXPECT_TRUE(log.results.empty());
}

TEST(PrismLog, FindsErrorsOfPrismGames) {
  PrismLog conj = read_prism_log(games_fixture("outg_mdp_conj.log"));
  ASSERT_EQ(conj.errors.size(), 1u);
  EXPECT_EQ(conj.errors[0].line, 63);
  PrismLog player = read_prism_log(games_fixture("outg_mdp_smgsyntax.log"));
  ASSERT_EQ(player.errors.size(), 1u);
  EXPECT_EQ(player.errors[0].text, "Unknown player \"p1\".");
}

TEST(PrismLog, FindsWarnings) {
  PrismLog log = read_prism_log(prism_fixture("out_p5_lp_adv.log"));
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0].text, "Disabling Prob1 since this is needed for adversary generation");
  EXPECT_TRUE(log.errors.empty());
  PrismLog games = read_prism_log(games_fixture("outg_p3_strat.log"));
  ASSERT_EQ(games.warnings.size(), 1u);
  EXPECT_EQ(games.warnings[0].text, "Switching to explicit engine to allow strategy generation.");
}

TEST(PrismLog, DetectsOutOfMemoryAndJavaExceptions) {
  PrismLog log = parse_prism_log(
      "PRISM\n=====\n\nVersion: 4.10.2-dev\n\nException in thread \"main\" "
      "java.lang.OutOfMemoryError: Java heap space\n\tat prism.Foo.bar(Foo.java:1)\n");
  EXPECT_TRUE(log.out_of_memory);
  ASSERT_EQ(log.exceptions.size(), 1u);
  EXPECT_EQ(log.exceptions[0].line, 6);
}

TEST(PrismLog, EmptyOrForeignTextHasNoBanner) {
  PrismLog log = parse_prism_log("garbage\n\x01\x02 not prism\nResult\n");
  EXPECT_TRUE(log.program.empty());
  EXPECT_TRUE(log.version.empty());
  EXPECT_TRUE(log.results.empty());
  EXPECT_EQ(log.program_and_version(), "PRISM (unknown version)");
  EXPECT_TRUE(parse_prism_log("").errors.empty());
}

TEST(PrismLog, MissingFileIsAnExternalErrorNamingIt) {
  try {
    read_prism_log("/nonexistent/dir/run.log");
    FAIL();
  } catch (const ExternalError& e) {
    EXPECT_EQ(e.log_path(), "/nonexistent/dir/run.log");
  }
}

// A log (or adversary, states file) far larger than PRISM writes for our models is refused by
// its size before it is read: here a sparse 300 MiB file, which takes no disk.
TEST(PrismLog, AnOversizedFileIsRefusedBeforeItIsRead) {
  const std::string path = ::testing::TempDir() + "oversized-prism.log";
  { std::ofstream(path) << "PRISM\n=====\n"; }
  std::filesystem::resize_file(path, std::uintmax_t{300} << 20);
  for (auto read : {+[](const std::string& p) { read_prism_log(p); },
                    +[](const std::string& p) { read_adversary(p); }}) {
    try {
      read(path);
      ADD_FAILURE() << "read a 300 MiB file";
    } catch (const ExternalError& e) {
      EXPECT_EQ(e.log_path(), path);
      EXPECT_NE(std::string(e.what()).find("300.0 MiB, above the 256 MiB"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}

// A FIFO at the log's path would block a reader forever; a directory is no log either.
TEST(PrismLog, AFifoOrADirectoryIsRefusedWithoutBlocking) {
  const std::string fifo = ::testing::TempDir() + "prism-log.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, ::testing::TempDir()}) {
    try {
      read_prism_log(path);
      ADD_FAILURE() << "read " << path;
    } catch (const ExternalError& e) {
      EXPECT_EQ(e.log_path(), path);
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace tradeoff

namespace tradeoff {
namespace {

TEST(PrismLog, RealErrorsOnTheExportedModel) {
  PrismLog mixed = read_prism_log(games_fixture("tiny-scenario/mixed_p_objective.log"));
  ASSERT_EQ(mixed.errors.size(), 1u);
  EXPECT_EQ(mixed.errors[0].line, 46);
  EXPECT_EQ(mixed.errors[0].text.rfind("Expression cannot occur in SMG multi-objective query", 0), 0u);
  // The launcher script's own check of -javamaxmem: an Error: line before any banner.
  PrismLog mem = read_prism_log(games_fixture("tiny-scenario/bad_javamaxmem.log"));
  ASSERT_EQ(mem.errors.size(), 1u);
  EXPECT_EQ(mem.errors[0].text, "Invalid value for -javamaxmem switch.");
  EXPECT_TRUE(mem.program.empty());
  PrismLog oom = read_prism_log(prism_fixture("tiny-scenario/oom_javamaxmem_3m.log"));
  EXPECT_TRUE(oom.out_of_memory);
  EXPECT_EQ(oom.errors.size(), 1u);
  PrismLog timeout = read_prism_log(games_fixture("tiny-scenario/timeout_killed.log"));
  EXPECT_EQ(timeout.program, "PRISM-games");
  EXPECT_TRUE(timeout.results.empty());
  EXPECT_TRUE(timeout.errors.empty());
}

// The Java virtual machine refusing to start (the real launcher with -javamaxmem 1m and with a
// heap no machine has): HotSpot's reason follows its failure line, the java launcher's precedes it.
TEST(PrismLog, JvmThatDidNotStartGivesItsReason) {
  PrismLog small = read_prism_log(prism_fixture("tiny-scenario/jvm_javamaxmem_1m.log"));
  EXPECT_TRUE(small.jvm_failed);
  EXPECT_EQ(small.jvm_failure.line, 2);
  EXPECT_EQ(small.jvm_failure.text, "Too small maximum heap");
  EXPECT_FALSE(small.out_of_memory);
  PrismLog invalid = read_prism_log(prism_fixture("tiny-scenario/jvm_javamaxmem_invalid.log"));
  EXPECT_TRUE(invalid.jvm_failed);
  EXPECT_EQ(invalid.jvm_failure.line, 1);
  EXPECT_EQ(invalid.jvm_failure.text, "Invalid maximum heap size: -Xmx99999999999g");
  // A run that started has no such failure, out of memory included.
  EXPECT_FALSE(read_prism_log(prism_fixture("tiny-scenario/oom_javamaxmem_3m.log")).jvm_failed);
  EXPECT_FALSE(read_prism_log(prism_fixture("out_p1.log")).jvm_failed);
}

TEST(PrismLog, VersionOutputsOfTheRealPrograms) {
  EXPECT_EQ(test::slurp(prism_fixture("tiny-scenario/version.log")), "PRISM version 4.10.2-dev\n");
  EXPECT_EQ(test::slurp(games_fixture("tiny-scenario/version.log")),
            "PRISM-games version 3.2.5-dev\n");
}

}  // namespace
}  // namespace tradeoff
