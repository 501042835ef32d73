// Runs the exported models and every exported property through the real PRISM and PRISM-games
// when they are found (TRADEOFF_PRISM / TRADEOFF_PRISM_GAMES, else `prism` in PATH, told apart by
// the banner), and checks PRISM's single-objective results against a backward pass to 1e-9.
// Without them every test is skipped with a message saying how to point the tests at them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario_loader.h"
#include "common/progress.h"
#include "exporters/explicit_reader.h"
#include "exporters/export_all.h"
#include "golden_files.h"
#include "reference_values.h"
#include "sample_mdp.h"
#include "test/external_programs.h"

namespace tradeoff::exporters {
namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `prism args...` in `dir` (with a 600 s limit) and returns its console output.
std::string run_prism(const std::string& prism, const std::string& dir, const std::vector<std::string>& args) {
  std::string cmd = "cd " + shell_quote(dir) + " && timeout 600 " + shell_quote(prism);
  for (const std::string& a : args) cmd += " " + shell_quote(a);
  cmd += " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

// The executable for PRISM (games = false) or PRISM-games, or "" if none is found.
std::string find_prism(bool games) {
  if (const char* env = std::getenv(games ? "TRADEOFF_PRISM_GAMES" : "TRADEOFF_PRISM"))
    if (*env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string d; std::getline(ss, d, ':');) {
    const fs::path candidate = fs::path(d) / "prism";
    if (!fs::exists(candidate)) continue;
    const bool is_games = run_prism(candidate.string(), ".", {"-version"}).find("PRISM-games") != std::string::npos;
    if (is_games == games) return candidate.string();
  }
  return "";
}

std::vector<std::string> error_lines(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error", 0) == 0) out.push_back(line);
  return out;
}

std::vector<std::string> results(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Result: ", 0) == 0) out.push_back(line.substr(8));
  return out;
}

double number(const std::string& result) { return std::stod(result.substr(0, result.find(' '))); }

const TriangularMdp& tiny_mdp() {
  static const TriangularMdp mdp = [] {
    Progress::set_enabled(false);
    BuildOptions opt;
    opt.threads = 2;
    opt.show_progress = false;
    return build_mdp(load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml"), opt);
  }();
  return mdp;
}

struct Case {
  const char* name;
  const TriangularMdp& (*mdp)();
  bool duration;
};
// The case's name in test names and messages (the default prints the struct's bytes, pointers included).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
const TriangularMdp& small() {
  static const TriangularMdp m = test::small_mdp();
  return m;
}
const Case kCases[] = {{"small", small, false}, {"small-duration", small, true}, {"tiny", tiny_mdp, false}};

class RealPrism : public ::testing::TestWithParam<Case> {
 protected:
  std::string export_to(const std::string& name) {
    const std::string dir = test::temp_dir(std::string("prism-") + GetParam().name + "-" + name);
    ExportOptions o;
    o.properties.duration_objective = GetParam().duration;
    export_all(GetParam().mdp(), dir, ExportFormats::all(), o);
    return dir;
  }
};

TEST_P(RealPrism, EveryPropertyRunsAndSingleObjectivesMatchTheBackwardPass) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("mdp");
  const std::string log = run_prism(prism, dir, {"model.prism", "model.props"});
  EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
  const auto r = results(log);
  ASSERT_EQ(r.size(), GetParam().duration ? 11u : 9u) << log;
  const TriangularMdp& mdp = GetParam().mdp();
  using test::Optimum;
  const StateId none = static_cast<StateId>(mdp.state_count());
  EXPECT_NEAR(number(r[5]), test::optimal_value(mdp, mdp.targ(), Optimum::max), 1e-9);
  EXPECT_NEAR(number(r[6]), test::optimal_value(mdp, mdp.coll(), Optimum::min), 1e-9);
  EXPECT_NEAR(number(r[7]), test::optimal_value(mdp, none, Optimum::min, test::energy_of), 1e-9);
  EXPECT_NEAR(number(r[8]), test::optimal_value(mdp, none, Optimum::min, test::energy_loc_of), 1e-9);
  if (GetParam().duration) {
    EXPECT_NEAR(number(r[9]), test::optimal_value(mdp, none, Optimum::min, test::duration_of), 1e-9);
  }
  // The P and the one-shot-reward encodings of the constrained query agree (both may be NaN).
  if (r[3] == "NaN" || r[4] == "NaN")
    EXPECT_EQ(r[3], r[4]);
  else
    EXPECT_NEAR(number(r[3]), number(r[4]), 1e-9 * std::max(1.0, std::fabs(number(r[3]))));
  for (std::size_t k : {0u, 1u, 2u}) EXPECT_EQ(r[k].front(), '[') << "Pareto curve " << k + 1 << ": " << r[k];
}

TEST_P(RealPrism, ImportsTheExplicitFiles) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("explicit");
  std::ofstream(dir + "/import.props")
      << "Pmax=? [ F \"targ\" ]\nmulti(R{\"energy\"}min=? [ C ])\nmulti(R{\"duration\"}min=? [ C ])\n";
  const std::string log = run_prism(
      prism, dir,
      {"-importmodel", "model.tra,sta,lab", "-importtransrewards", "model-energy.trew", "-importtransrewards",
       "model-energy_loc.trew", "-importtransrewards", "model-duration.trew", "import.props"});
  EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
  const auto r = results(log);
  ASSERT_EQ(r.size(), 3u) << log;
  const TriangularMdp& mdp = GetParam().mdp();
  const StateId none = static_cast<StateId>(mdp.state_count());
  EXPECT_NEAR(number(r[0]), test::optimal_value(mdp, mdp.targ(), test::Optimum::max), 1e-9);
  EXPECT_NEAR(number(r[1]), test::optimal_value(mdp, none, test::Optimum::min, test::energy_of), 1e-9);
  EXPECT_NEAR(number(r[2]), test::optimal_value(mdp, none, test::Optimum::min, test::duration_of), 1e-9);
}

// model.props on the imported explicit files: every property but 5 runs, and 5 stops with the
// error its comment in model.props announces (the one-shot rewards need model.prism's SINK; a
// .trew cannot carry them, PRISM's import keeps one reward per choice); property 4 gives there
// what property 5 gives on model.prism.
TEST_P(RealPrism, ModelPropsOnTheExplicitImportFailOnlyAtPropertyFiveAsAnnounced) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("props-import");
  EXPECT_THAT(test::read_file(dir + "/model.props"), ::testing::HasSubstr("-importmodel stops here with\n"
                                                                          "// \"Invalid reward structure index\""));
  const std::vector<std::string> import = {"-importmodel", "model.tra,sta,lab", "-importtransrewards",
                                           "model-energy.trew", "-importtransrewards", "model-energy_loc.trew",
                                           "-importtransrewards", "model-duration.trew", "model.props"};
  const std::string log = run_prism(prism, dir, import);
  const auto errors = error_lines(log);
  ASSERT_EQ(errors.size(), 1u) << log;
  EXPECT_THAT(errors[0], ::testing::HasSubstr("Invalid reward structure index \"targ_r\""));
  // The error comes right after property 5 is announced, and every other property has a result.
  const auto checked = log.find("Model checking: multi(R{\"energy\"}min=? [ C ], R{\"targ_r\"}");
  ASSERT_NE(checked, std::string::npos) << log;
  EXPECT_LT(checked, log.find("Invalid reward structure index"));
  const auto r = results(log);
  ASSERT_EQ(r.size(), GetParam().duration ? 10u : 8u) << log;
  const auto on_model = results(run_prism(prism, dir, {"model.prism", "model.props", "-prop", "5"}));
  ASSERT_EQ(on_model.size(), 1u);
  if (r[3] == "NaN" || on_model[0] == "NaN")
    EXPECT_EQ(r[3], on_model[0]);
  else
    EXPECT_NEAR(number(r[3]), number(on_model[0]), 1e-9 * std::max(1.0, std::fabs(number(on_model[0]))));
}

TEST_P(RealPrism, OurReaderReadsPrismsExportOfOurModel) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("reexport");
  const std::string log =
      run_prism(prism, dir, {"model.prism", "-exportmodel", "prism.tra,sta,lab,trew:precision=17"});
  EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
  ExplicitReadInfo info;
  const TriangularMdp back = read_explicit_model(dir + "/prism.tra", &info);
  const TriangularMdp& mdp = GetParam().mdp();
  EXPECT_EQ(info.rewards_read, (std::vector<std::string>{"energy", "energy_loc", "duration"}));
  EXPECT_EQ(info.rewards_ignored, (std::vector<std::string>{"targ_r", "coll_r"}));
  using test::Optimum;
  EXPECT_NEAR(test::optimal_value(back, back.targ(), Optimum::max), test::optimal_value(mdp, mdp.targ(), Optimum::max), 1e-12);
  EXPECT_NEAR(test::optimal_value(back, back.coll(), Optimum::min), test::optimal_value(mdp, mdp.coll(), Optimum::min), 1e-12);
  const StateId none_b = static_cast<StateId>(back.state_count()), none = static_cast<StateId>(mdp.state_count());
  EXPECT_NEAR(test::optimal_value(back, none_b, Optimum::min, test::energy_of),
              test::optimal_value(mdp, none, Optimum::min, test::energy_of), 1e-9);
  EXPECT_NEAR(test::optimal_value(back, none_b, Optimum::max, test::duration_of),
              test::optimal_value(mdp, none, Optimum::max, test::duration_of), 1e-9);
}

TEST_P(RealPrism, PrismGamesComputesTheParetoSetsAndTheSingleObjective) {
  const std::string games = find_prism(true);
  if (games.empty())
    TRADEOFF_SKIP_WITHOUT_PRISM("PRISM-games not found: set TRADEOFF_PRISM_GAMES to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("games");
  const int n = GetParam().duration ? 6 : 5;
  for (int prop = 1; prop <= n; ++prop) {
    const bool pareto = prop <= n - 2;  // the last two are achievability and Pmax
    std::vector<std::string> args = {"model-games.prism", "model-games.props", "-prop", std::to_string(prop)};
    if (pareto) args.insert(args.end(), {"-pareto", "-paretoepsilon", "0"});
    const std::string log = run_prism(games, dir, args);
    EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << "property " << prop << "\n" << log;
    if (pareto) {
      EXPECT_NE(log.find("Resulting Pareto set:"), std::string::npos) << log;
    }
    if (prop == n) {
      const auto r = results(log);
      ASSERT_EQ(r.size(), 1u) << log;
      EXPECT_NEAR(number(r[0]), test::optimal_value(GetParam().mdp(), GetParam().mdp().targ(), test::Optimum::max), 1e-9);
    }
  }
}

// The shipped 300-waypoint patrol, bounded by its automatic window (docs/semantics.md): its
// model.prism loads in PRISM's explicit engine (the symbolic one builds the 11,000-command module
// for longer than a test may take; docs/exporters.md) and its explicit files import; both give
// the backward pass's optima, and PRISM builds exactly the states that init reaches.
TEST(LongMissionInPrism, BoundedWarehouseLoadsAsModelAndAsExplicitFiles) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  BuildOptions opt;
  opt.particles = 200;
  opt.threads = 2;
  opt.show_progress = false;
  const TriangularMdp mdp = build_mdp(load_scenario(std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/warehouse-patrol.yaml"), opt);
  ASSERT_EQ(mdp.waypoints(), 300);
  ASSERT_LT(mdp.states().size() / 4, mdp.state_count() - std::count_if(mdp.states().begin(), mdp.states().end(),
                                                                        [](const MdpState& st) { return st.built; }))
      << "the window should leave most of the triangle unbuilt";
  const std::string dir = test::temp_dir("prism-warehouse");
  export_all(mdp, dir, ExportFormats::all(), ExportOptions{});
  // The explicit engine has no multi-objective queries for MDPs, so model.prism gets the
  // single-objective reward until the mission is over; the imported files go to the default
  // engine, multi() and all.
  std::ofstream(dir + "/single.props") << "Pmax=? [ F \"targ\" ]\nPmin=? [ F \"coll\" ]\nR{\"energy\"}min=? [ F (\"coll\" | \"targ\" | \"free\") ]\n";
  std::ofstream(dir + "/multi.props") << "Pmax=? [ F \"targ\" ]\nPmin=? [ F \"coll\" ]\nmulti(R{\"energy\"}min=? [ C ])\n";
  // The states init reaches through transitions of positive probability.
  std::vector<bool> seen(mdp.state_count(), false);
  std::vector<StateId> stack = {mdp.initial()};
  seen[mdp.initial()] = true;
  std::size_t reachable = 1;
  while (!stack.empty()) {
    const StateId s = stack.back();
    stack.pop_back();
    for (const Choice& c : mdp.state(s).choices)
      for (const Transition& t : c.transitions)
        if (t.count > 0 && !seen[t.target]) {
          seen[t.target] = true;
          ++reachable;
          stack.push_back(t.target);
        }
  }
  const StateId none = static_cast<StateId>(mdp.state_count());
  auto check = [&](const std::string& log, std::size_t states) {
    EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
    EXPECT_NE(log.find("States:      " + std::to_string(states) + " "), std::string::npos) << log;
    const auto r = results(log);
    ASSERT_EQ(r.size(), 3u) << log;
    EXPECT_NEAR(number(r[0]), test::optimal_value(mdp, mdp.targ(), test::Optimum::max), 1e-9);
    EXPECT_NEAR(number(r[1]), test::optimal_value(mdp, mdp.coll(), test::Optimum::min), 1e-9);
    EXPECT_NEAR(number(r[2]), test::optimal_value(mdp, none, test::Optimum::min, test::energy_of),
                1e-9 * test::optimal_value(mdp, none, test::Optimum::min, test::energy_of));
  };
  // model.prism has SINK besides the MDP's states.
  check(run_prism(prism, dir, {"model.prism", "single.props", "-explicit"}), reachable + 1);
  check(run_prism(prism, dir,
                  {"-importmodel", "model.tra,sta,lab", "-importtransrewards", "model-energy.trew", "-importtransrewards",
                   "model-energy_loc.trew", "-importtransrewards", "model-duration.trew", "multi.props"}),
        reachable);
}

INSTANTIATE_TEST_SUITE_P(Exported, RealPrism, ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace tradeoff::exporters
