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
#include "exporters/prism_model_writer.h"
#include "exporters/prism_props_writer.h"
#include "solver/mixture.h"
#include "solver/pareto_front.h"
#include "solver/policy.h"
#include "solver/random_mdp.h"
#include "solver/reference_schedules.h"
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

// "Collision before waypoint k", computed on the MDP without PRISM: the probability of reaching
// coll from a decision state s_i^j with i < k through such states only (a step out of one of them
// may jump past k, sbo, and still counts). `policy` fixes the choices, else the optimum `opt`.
double collision_before(const TriangularMdp& mdp, int k, test::Optimum opt, const Policy* policy = nullptr) {
  std::vector<double> v(mdp.state_count(), 0.0);
  for (StateId s = static_cast<StateId>(mdp.state_count()); s-- > 0;) {  // targets have larger indices
    const MdpState& st = mdp.state(s);
    if (s == mdp.coll()) v[s] = 1.0;
    if (st.kind != StateKind::decision || st.i >= k) continue;
    double best = opt == test::Optimum::max ? -1.0 : 2.0, mixed = 0.0;
    for (std::size_t c = 0; c < st.choices.size(); ++c) {
      double x = 0.0;
      for (const Transition& t : st.choices[c].transitions) x += t.probability * v[t.target];
      best = opt == test::Optimum::max ? std::max(best, x) : std::min(best, x);
      if (policy) mixed += policy->probability(s, c) * x;
    }
    v[s] = policy ? mixed : best;
  }
  return v[mdp.initial()];
}

// The values of the property file's first property for k = 0..n (PRISM's -const k=0:n runs them
// in that order).
std::vector<double> numbers(const std::vector<std::string>& r) {
  std::vector<double> out;
  for (const std::string& x : r) out.push_back(number(x));
  return out;
}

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
// Two localization modules (gnss, lidar): actions on_gnss, sbo_lidar, ..., states s_i^{j,m}.
const TriangularMdp& two_modules() {
  static const TriangularMdp m = random_triangular_mdp(two_module_options(5, 3, 200));
  return m;
}
const Case kCases[] = {{"small", small, false},
                       {"small-duration", small, true},
                       {"tiny", tiny_mdp, false},
                       {"two-modules", two_modules, false}};

// The largest probability of reaching a state localized at waypoint k (s_k^k, or s_k^{k,m} for
// any module m), by a backward pass (every transition goes to a larger state index).
double localized_at(const TriangularMdp& mdp, int k) {
  std::vector<double> v(mdp.state_count(), 0.0);
  for (StateId s = static_cast<StateId>(mdp.state_count()); s-- > 0;) {
    const MdpState& st = mdp.state(s);
    if (st.kind != StateKind::decision) continue;
    if (st.i == k && st.j == k) {
      v[s] = 1.0;
      continue;
    }
    double best = 0.0;
    for (const Choice& c : st.choices) {
      double x = 0.0;
      for (const Transition& t : c.transitions) x += t.probability * v[t.target];
      best = std::max(best, x);
    }
    v[s] = best;
  }
  return v[mdp.initial()];
}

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
  ASSERT_EQ(r.size(), 14u) << log;  // every case's MDP has durations: properties 10 and 11 too
  const TriangularMdp& mdp = GetParam().mdp();
  using test::Optimum;
  const StateId none = static_cast<StateId>(mdp.state_count());
  EXPECT_NEAR(number(r[5]), test::optimal_value(mdp, mdp.targ(), Optimum::max), 1e-9);
  EXPECT_NEAR(number(r[6]), test::optimal_value(mdp, mdp.coll(), Optimum::min), 1e-9);
  EXPECT_NEAR(number(r[7]), test::optimal_value(mdp, none, Optimum::min, test::energy_of), 1e-9);
  EXPECT_NEAR(number(r[8]), test::optimal_value(mdp, none, Optimum::min, test::energy_loc_of), 1e-9);
  EXPECT_NEAR(number(r[9]), test::optimal_value(mdp, none, Optimum::min, test::duration_of), 1e-9);
  // The waypoint properties at k = (n+1)/2, over the formulas wp and "localized".
  const int k = example_waypoint(mdp);
  EXPECT_NEAR(number(r[11]), collision_before(mdp, k, Optimum::max), 1e-9);
  EXPECT_NEAR(number(r[12]), collision_before(mdp, k, Optimum::min), 1e-9);
  EXPECT_NEAR(number(r[13]), localized_at(mdp, k), 1e-9);
  if (mdp.modules() == 1) {
    EXPECT_NEAR(number(r[13]), test::optimal_value(mdp, mdp.decision_state(k, k), Optimum::max), 1e-9);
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
  // Every property of the file but 5 has its result, the duration and waypoint ones included.
  std::size_t properties = 0;
  {
    std::istringstream props(test::read_file(dir + "/model.props"));
    for (std::string line; std::getline(props, line);)
      if (!line.empty() && line.rfind("//", 0) != 0) ++properties;
  }
  ASSERT_GE(properties, 12u);
  ASSERT_EQ(r.size(), properties - 1) << log;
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

// "Collision before waypoint k" for every k, as a PRISM user types it over the formula wp, in the
// MDP (Pmax, Pmin) against the backward pass over the states with i < k.
TEST_P(RealPrism, CollisionBeforeEveryWaypointMatchesTheBackwardPass) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = export_to("waypoints");
  const TriangularMdp& mdp = GetParam().mdp();
  const int n = mdp.waypoints();
  std::ofstream(dir + "/waypoints.props") << "const int k;\nPmax=? [ wp<k U \"coll\" ]\nPmin=? [ wp<k U \"coll\" ]\n";
  const std::string log = run_prism(prism, dir, {"model.prism", "waypoints.props", "-const", "k=0:" + std::to_string(n + 1)});
  EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
  const auto r = numbers(results(log));
  ASSERT_EQ(r.size(), 2u * (n + 2)) << log;
  bool some_positive = false;
  for (int k = 0; k <= n + 1; ++k) {
    EXPECT_NEAR(r[k], collision_before(mdp, k, test::Optimum::max), 1e-9) << "Pmax, k=" << k;
    EXPECT_NEAR(r[n + 2 + k], collision_before(mdp, k, test::Optimum::min), 1e-9) << "Pmin, k=" << k;
    some_positive = some_positive || r[k] > 0.0;
  }
  EXPECT_TRUE(some_positive) << "the case should collide before some waypoint";
  // Past the last waypoint it is every collision.
  EXPECT_NEAR(r[n + 1], test::optimal_value(mdp, mdp.coll(), test::Optimum::max), 1e-9);
}

// The schedules the case's model-sched.prism fixes: sigma_on, sigma_off and a randomized mixture
// of the first and last Pareto vertices of (P_targ, P_coll, E_energy).
std::vector<std::pair<std::string, Policy>> schedules_of(const TriangularMdp& mdp) {
  const ParetoFront front = compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy});
  return {{"sigma_on", Policy::deterministic(mdp, sigma_on_choices(mdp))},
          {"sigma_off", Policy::deterministic(mdp, sigma_off_choices(mdp))},
          {"mixed", mixture_policy(mdp, {front.vertices.front().choice, front.vertices.back().choice}, {0.3, 0.7})}};
}

FixedSchedule fixed(const TriangularMdp& mdp, const std::string& name, const Policy& p) {
  FixedSchedule f{name, {}};
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    f.probability.emplace_back();
    for (std::size_t c = 0; c < mdp.state(s).choices.size(); ++c) f.probability.back().push_back(p.probability(s, c));
  }
  return f;
}

// model-sched.prism under each sched value gives that schedule's values as the embedded
// evaluation does (P_targ, P_coll, E_energy, E_energy_loc, E_duration), and its waypoint property
// the backward pass under the schedule; values of sched that name no schedule are refused.
TEST_P(RealPrism, ScheduleFixedModelGivesTheSchedulesValues) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const TriangularMdp& mdp = GetParam().mdp();
  const auto schedules = schedules_of(mdp);
  bool randomized = false;
  for (StateId s = 0; s < mdp.state_count(); ++s) randomized = randomized || !schedules[2].second.is_deterministic(s);
  ASSERT_TRUE(randomized) << "the mixture should randomize somewhere";
  std::vector<FixedSchedule> files;
  for (const auto& [name, p] : schedules) files.push_back(fixed(mdp, name, p));
  const std::string dir = test::temp_dir(std::string("prism-sched-") + GetParam().name);
  write_schedule_files(mdp, files, dir);
  const int k = example_waypoint(mdp);
  for (std::size_t K = 1; K <= schedules.size(); ++K) {
    const Policy& p = schedules[K - 1].second;
    const std::string log = run_prism(prism, dir, {"model-sched.prism", "model-sched.props", "-const", "sched=" + std::to_string(K)});
    EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
    const auto r = numbers(results(log));
    ASSERT_EQ(r.size(), 7u) << log;
    const ObjectiveValues v = evaluate_policy(mdp, p);
    const std::string what = schedules[K - 1].first;
    EXPECT_NEAR(r[0], v.p_targ, 1e-9) << what;
    EXPECT_NEAR(r[1], v.p_coll, 1e-9) << what;
    EXPECT_NEAR(r[2], v.energy_j, 1e-9 * std::max(1.0, v.energy_j)) << what;
    EXPECT_NEAR(r[3], v.energy_loc_j, 1e-9 * std::max(1.0, v.energy_loc_j)) << what;
    EXPECT_NEAR(r[4], v.duration_s, 1e-9 * std::max(1.0, v.duration_s)) << what;
    EXPECT_NEAR(r[5], collision_before(mdp, k, test::Optimum::max, &p), 1e-9) << what;
  }
  for (const std::string& bad : std::vector<std::string>{"0", std::to_string(schedules.size() + 1), "-1"}) {
    const std::string log = run_prism(prism, dir, {"model-sched.prism", "model-sched.props", "-const", "sched=" + bad});
    EXPECT_THAT(error_lines(log), ::testing::Contains(::testing::HasSubstr("Invalid range"))) << "sched=" << bad << "\n" << log;
    EXPECT_THAT(results(log), ::testing::IsEmpty()) << "sched=" << bad;
  }
  // A one-schedule file (`tradeoff schedule`) defines sched, so that any -const sched is refused.
  write_schedule_files(mdp, {files[2]}, dir, "one", /*selectable=*/false);
  const std::string one = run_prism(prism, dir, {"one.prism", "one.props", "-prop", "1"});
  EXPECT_THAT(error_lines(one), ::testing::IsEmpty()) << one;
  ASSERT_EQ(results(one).size(), 1u) << one;
  EXPECT_NEAR(number(results(one)[0]), evaluate_policy(mdp, schedules[2].second).p_targ, 1e-9);
  const std::string one_bad = run_prism(prism, dir, {"one.prism", "one.props", "-prop", "1", "-const", "sched=2"});
  EXPECT_THAT(error_lines(one_bad), ::testing::Contains(::testing::HasSubstr("already been defined"))) << one_bad;
}

// The formulas wp, lastloc, lastmod and the labels "localized" and "by_NAME" of a two-module
// model.prism, as PRISM evaluates them, at every state against the MDP's own (i, j, m).
TEST(RealPrismModules, StateFormulasNameTheWaypointsAndTheModule) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const TriangularMdp& mdp = two_modules();
  const std::string dir = test::temp_dir("prism-modules-formulas");
  export_all(mdp, dir, ExportFormats::all(), ExportOptions{});
  std::string facts = "true";
  std::string gnss = "false", lidar = "false";
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    const bool decision = st.kind == StateKind::decision;
    const int wp = decision ? st.i : -1, lastloc = decision ? st.j : -1, lastmod = decision && st.j >= 1 ? st.m : -1;
    const std::string localized = decision && st.i == st.j ? "\"localized\"" : "!\"localized\"";
    facts += " & (s=" + std::to_string(s) + " => (wp=" + std::to_string(wp) + " & lastloc=" + std::to_string(lastloc) +
             " & lastmod=" + std::to_string(lastmod) + " & " + localized + "))";
    if (lastmod == 0) gnss += " | s=" + std::to_string(s);
    if (lastmod == 1) lidar += " | s=" + std::to_string(s);
  }
  std::ofstream(dir + "/formulas.props") << "filter(forall, " << facts << ")\n"
                                         << "filter(forall, \"by_gnss\" <=> (" << gnss << "))\n"
                                         << "filter(forall, \"by_lidar\" <=> (" << lidar << "))\n";
  const std::string log = run_prism(prism, dir, {"model.prism", "formulas.props"});
  EXPECT_THAT(error_lines(log), ::testing::IsEmpty()) << log;
  EXPECT_EQ(results(log), (std::vector<std::string>{"true", "true", "true"})) << log;
  // The model names the modules' actions and states as PRISM identifiers and comments.
  std::ifstream in(dir + "/model.prism");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("[on_gnss] s=0 "), std::string::npos);
  EXPECT_NE(text.find("[on_lidar] s=0 "), std::string::npos);
  EXPECT_NE(text.find("[sbo_lidar]"), std::string::npos);
  EXPECT_NE(text.find("s_1^1,lidar: decision point 1, last localized at waypoint 1 by lidar"), std::string::npos);
  EXPECT_NE(text.find("Localization modules (m): 0 = gnss, 1 = lidar."), std::string::npos);
}

// The models without schedules refuse a sched value instead of answering for another model:
// model.prism and model-games.prism define sched = 0, and model-robust.prism as `export` writes it
// (no schedules) allows 0 alone.
TEST(UnknownSchedule, IsRefusedByEveryModelFile) {
  const std::string prism = find_prism(false);
  if (prism.empty()) TRADEOFF_SKIP_WITHOUT_PRISM("PRISM not found: set TRADEOFF_PRISM to its bin/prism (or put it in PATH)");
  const std::string dir = test::temp_dir("prism-unknown-sched");
  export_all(tiny_mdp(), dir, ExportFormats::all(), ExportOptions{});
  const std::string mdp_log = run_prism(prism, dir, {"model.prism", "model.props", "-prop", "6", "-const", "sched=1"});
  EXPECT_THAT(error_lines(mdp_log), ::testing::Contains(::testing::HasSubstr("\"sched\" has already been defined"))) << mdp_log;
  EXPECT_THAT(results(mdp_log), ::testing::IsEmpty());
  const std::string robust_bad = run_prism(prism, dir, {"model-robust.prism", "model-robust.props", "-prop", "1", "-const", "sched=1"});
  EXPECT_THAT(error_lines(robust_bad), ::testing::Contains(::testing::HasSubstr("Invalid range"))) << robust_bad;
  EXPECT_THAT(results(robust_bad), ::testing::IsEmpty());
  const std::string robust = run_prism(prism, dir, {"model-robust.prism", "model-robust.props", "-prop", "1", "-const", "sched=0"});
  EXPECT_THAT(error_lines(robust), ::testing::IsEmpty()) << robust;
  EXPECT_EQ(results(robust).size(), 1u) << robust;
  const std::string games = find_prism(true);
  if (games.empty()) return;  // PRISM-games' check of model-games.prism is optional here
  const std::string games_log = run_prism(games, dir, {"model-games.prism", "model-games.props", "-prop", "5", "-const", "sched=1"});
  EXPECT_THAT(error_lines(games_log), ::testing::Contains(::testing::HasSubstr("already been defined"))) << games_log;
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
