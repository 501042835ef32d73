// `tradeoff export` end to end: the executable on an mdp.json and on explicit files, and its
// errors for missing or corrupt input (exit code 2 and a message naming the file).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>

#include "abstraction/mdp_json.h"
#include "golden_files.h"
#include "sample_mdp.h"

namespace tradeoff {
namespace {

using ::testing::HasSubstr;

struct CommandRun {
  int exit_code;
  std::string output;
};

CommandRun run_tradeoff(const std::string& args) {
  const std::string cmd = std::string(TRADEOFF_BINARY) + " export " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

class CmdExport : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(TRADEOFF_BINARY)) GTEST_SKIP() << "the tradeoff executable is not built: " << TRADEOFF_BINARY;
    dir_ = test::temp_dir("cmd");
  }
  std::string dir_;
};

TEST_F(CmdExport, ExportsAnOutputDirectoryWithMdpJson) {
  write_mdp_json(test::small_mdp(), dir_ + "/mdp.json");
  const CommandRun r = run_tradeoff(dir_ + " -o " + dir_ + "/export");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"model.prism", "model.props", "model-games.prism", "model-games.props", "model.tra",
                        "model.lab", "model.sta", "model-energy.trew", "model.dot"})
    EXPECT_EQ(test::read_file(dir_ + "/export/" + f), test::read_file(test::golden_path("small", f))) << f;
}

TEST_F(CmdExport, SelectsFormatsAndReadsExplicitFiles) {
  write_mdp_json(test::small_mdp(), dir_ + "/mdp.json");
  CommandRun r = run_tradeoff(dir_ + "/mdp.json -o " + dir_ + "/a --format explicit");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/a/model.prism"));
  r = run_tradeoff(dir_ + "/a/model.tra -o " + dir_ + "/b --format prism,props --objectives E_energy,E_duration");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(test::read_file(dir_ + "/b/model.props"), HasSubstr("R{\"duration\"}min=?"));
  EXPECT_THAT(test::read_file(dir_ + "/b/model.prism"), HasSubstr("general acyclic MDP"));
}

TEST_F(CmdExport, MissingOrCorruptInputIsAClearInputError) {
  CommandRun r = run_tradeoff(dir_ + " -o " + dir_ + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("mdp.json: no mdp.json in this directory (run 'tradeoff abstract' first)"));
  std::ofstream(dir_ + "/mdp.json") << "{\"format\": \"tradeoff-mdp\", \"version\": 1, \"waypoints\": 2,";
  r = run_tradeoff(dir_ + " -o " + dir_ + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("mdp.json: not valid JSON"));
  r = run_tradeoff(dir_ + "/nothing.json -o " + dir_ + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("nothing.json: no such file"));
  r = run_tradeoff(dir_ + " -o " + dir_ + "/out --format pdf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown format \"pdf\""));
}

}  // namespace
}  // namespace tradeoff
