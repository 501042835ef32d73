// --max-memory bounds every large allocation of the built `tradeoff`: reading mdp.json (refused
// by its size before it is parsed), the collision map of a huge workspace (bounded whatever the
// bounds), the closed-loop validation's runs (refused before they are allocated). Peak memory
// is measured on the child process (ru_maxrss).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

using testing::list_tree;
using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;

const std::string kTiny = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";

// The peak memory of a `tradeoff` that starts, reads its command line and fails at once: what
// every refused run costs before it allocates anything of its own (the binary, its libraries
// and, in sanitizer builds, the sanitizers' own tables), so that the bounds below measure only
// what a command allocated.
long baseline_rss_kib(const ScratchDir& scratch) {
  const auto r = run_cli({"pareto", scratch / "no-such-output"}, scratch.path());
  EXPECT_NE(r.exit_code, 0);
  return r.max_rss_kib;
}

// A valid mdp.json of 12 MB: the tiny MDP with its JSON padded by whitespace (which the parser
// must still read), so only its size is large.
TEST(MemoryCap, LargeMdpJsonIsRefusedBeforeParsing) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  ASSERT_EQ(run_cli({"abstract", kTiny, "-o", out, "-N", "100", "-q"}, scratch.path()).exit_code, 0);
  std::string json = slurp(out + "/mdp.json");
  json.insert(json.find('{') + 1, std::string(12 << 20, ' '));
  std::ofstream(out + "/mdp.json", std::ios::binary | std::ios::trunc) << json;

  const auto refused = run_cli({"pareto", out, "--max-memory", "100"}, scratch.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(out + "/mdp.json"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("memory cap of 100.0 MiB"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("bytes per byte of file"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/pareto.json"));
  // Less than the file's 12 MiB above the baseline: the file was not even read into memory.
  EXPECT_LT(refused.max_rss_kib, baseline_rss_kib(scratch) + 8 * 1024) << "the file was read before it was refused";

  // Under a cap it fits, the same file is read (the check is not a blanket refusal).
  const auto read = run_cli({"pareto", out, "--max-memory", "1000"}, scratch.path());
  EXPECT_EQ(read.exit_code, 0) << read.err;
}

// pareto.json is read back by `compare` (and `schedule`) under the same rule as mdp.json.
TEST(MemoryCap, LargeParetoJsonIsRefusedBeforeParsing) {
  ScratchDir scratch;
  const std::string a = scratch / "a", b = scratch / "b";
  for (const std::string& out : {a, b})
    ASSERT_EQ(run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "20", "-q", "--no-figures"}, scratch.path())
                  .exit_code,
              0);
  std::string json = slurp(b + "/pareto.json");
  json.insert(json.find('{') + 1, std::string(12 << 20, ' '));
  std::ofstream(b + "/pareto.json", std::ios::binary | std::ios::trunc) << json;

  const auto refused = run_cli({"compare", a, b, "-o", scratch / "cmp", "--no-figures", "--max-memory", "100"}, scratch.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(b + "/pareto.json"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("memory cap of 100.0 MiB"), std::string::npos) << refused.err;
  EXPECT_LT(refused.max_rss_kib, baseline_rss_kib(scratch) + 8 * 1024) << "the file was read before it was refused";
  EXPECT_TRUE(list_tree(scratch / "cmp").empty());

  const auto read = run_cli({"compare", a, b, "-o", scratch / "cmp", "--no-figures", "--max-memory", "1000"}, scratch.path());
  EXPECT_EQ(read.exit_code, 0) << read.err;
}

// The largest workspace the loader accepts (10^6 m^2): at the default 2 cm cells its collision
// map alone would be 2.5 * 10^9 bytes; it is built from coarser cells instead, and the whole
// abstraction stays far below the cap.
TEST(MemoryCap, HugeWorkspaceAbstractsWithinTheCap) {
  ScratchDir scratch;
  const std::string scenario = scratch / "huge.yaml", out = scratch / "out";
  {
    const std::string tiny = slurp(kTiny);
    std::ofstream(scenario) << std::regex_replace(
        tiny, std::regex("bounds: \\{[^}]*\\}"), "bounds: {x_min_m: 0, x_max_m: 1000, y_min_m: 0, y_max_m: 1000}");
  }
  ASSERT_NE(slurp(scenario).find("x_max_m: 1000,"), std::string::npos);
  const auto r = run_cli({"abstract", scenario, "-o", out, "-N", "100", "-j", "1", "-q", "--max-memory", "100"},
                         scratch.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
#if !defined(__SANITIZE_ADDRESS__)
  // 14 MB in the Release build. Under AddressSanitizer the peak is the sanitizer's (its shadow,
  // redzones and instrumented code: about 90 MB here even with no quarantine), not the tool's,
  // so the sanitizer pass checks the refusal rules and this bound is the Release pass's.
  EXPECT_LT(r.max_rss_kib, 100 * 1024) << "peak memory above --max-memory 100";
#endif
  EXPECT_TRUE(std::filesystem::exists(out + "/mdp.json"));
}

// 2 * 10^9 validation runs keep an outcome each (about 140 GB): refused before the abstraction
// starts, naming --runs and the cap, with no file written.
TEST(MemoryCap, ValidationRunsAboveTheCapAreRefusedBeforeAllocating) {
  ScratchDir scratch;
  const std::string out = scratch / "out";
  const auto r = run_cli({"run", kTiny, "-o", out, "-N", "100", "-R", "2000000000", "-q", "--no-figures",
                          "--max-memory", "100"},
                         scratch.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("above the memory cap of 100 MiB"), std::string::npos) << r.err;
  EXPECT_LT(r.max_rss_kib, baseline_rss_kib(scratch) + 32 * 1024) << "the runs were allocated before the refusal";
  EXPECT_TRUE(list_tree(out).empty());
}

}  // namespace
}  // namespace tradeoff
