// Runs the bad-input corpus of test/bad-inputs/cases.yaml: each CLI case runs the built
// `tradeoff` on a scratch copy of its folder and must exit with the listed code, print every
// listed substring (file, line or field, what was expected) on stderr, and leave no file behind
// (the output directory absent or empty, the case folder unchanged). Parser cases feed a PRISM
// file to its parser (no command reads a user-given PRISM log) and check the InputError text.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "driver/prism_explicit_files.h"
#include "driver/prism_log.h"
#include "driver/prism_results.h"
#include "test/cli/cli_runner.h"
#include "test/reliability/scratch_dir.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using testing::list_tree;
using testing::run_cli;
using testing::ScratchDir;

const std::string kCorpus = std::string(TRADEOFF_SOURCE_DIR) + "/test/bad-inputs";

struct BadInputCase {
  std::string name;
  std::vector<std::string> args;  // empty for parser cases
  int exit_code = 2;
  std::vector<std::string> stderr_parts;
  std::string parser, file;  // parser cases
};

std::vector<BadInputCase> load_cases() {
  std::vector<BadInputCase> cases;
  const YAML::Node root = YAML::LoadFile(kCorpus + "/cases.yaml");
  for (const auto& n : root) {
    BadInputCase c;
    c.name = n["name"].as<std::string>();
    if (n["args"]) c.args = n["args"].as<std::vector<std::string>>();
    if (n["exit"]) c.exit_code = n["exit"].as<int>();
    c.stderr_parts = n["stderr"].as<std::vector<std::string>>();
    if (n["parser"]) c.parser = n["parser"].as<std::string>();
    if (n["file"]) c.file = n["file"].as<std::string>();
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The message a parser case gives: the InputError text (empty if nothing was thrown).
std::string parser_message(const BadInputCase& c, const std::string& path) {
  const std::string text = testing::slurp(path);
  try {
    if (c.parser == "adversary") {
      (void)action_distributions(parse_adversary(text, path), path);
    } else if (c.parser == "states") {
      (void)parse_states(text, path);
    } else if (c.parser == "log_result") {
      (void)single_result(parse_prism_log(text), path);
    } else if (c.parser == "games_pareto") {
      (void)parse_games_pareto_set(text, path);
    } else {
      ADD_FAILURE() << "unknown parser " << c.parser;
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, RefusedWithAMessageAndNoOutput) {
  const BadInputCase& c = GetParam();
  ScratchDir scratch;
  const std::string case_dir = scratch / "case", out_dir = scratch / "out";
  // git keeps no empty folders, so a case that needs no input file may have no folder at all.
  if (fs::exists(kCorpus + "/" + c.name))
    fs::copy(kCorpus + "/" + c.name, case_dir, fs::copy_options::recursive);
  else
    fs::create_directories(case_dir);
  const auto before = list_tree(case_dir);

  std::string message;
  if (!c.parser.empty()) {
    message = parser_message(c, case_dir + "/" + c.file);
    EXPECT_FALSE(message.empty()) << "the parser accepted " << c.file;
  } else {
    std::vector<std::string> args;
    for (const std::string& a : c.args)
      args.push_back(replace_all(replace_all(a, "{case}", case_dir), "{out}", out_dir));
    fs::create_directories(scratch / "io");
    const testing::CliResult r = run_cli(args, scratch / "io");
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    EXPECT_NE(r.exit_code, 0);
    message = r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  for (const std::string& part : c.stderr_parts)
    EXPECT_NE(message.find(part), std::string::npos) << "missing \"" << part << "\" in: " << message;
  EXPECT_TRUE(list_tree(out_dir).empty()) << "files left in the output directory";
  EXPECT_EQ(list_tree(case_dir), before) << "files left next to the inputs";
}

std::string case_name(const ::testing::TestParamInfo<BadInputCase>& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()), case_name);

TEST(BadInputCorpus, HasAtLeastFortyCasesAndEveryFolderIsListed) {
  const auto cases = load_cases();
  EXPECT_GE(cases.size(), 40u);
  std::set<std::string> listed;
  for (const auto& c : cases) listed.insert(c.name);
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.is_directory()) {
      EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path();
    }
}

}  // namespace
}  // namespace tradeoff
