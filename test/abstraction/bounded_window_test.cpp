// The bounded abstraction (docs/semantics.md "Bounded window"): checked against the full MDP of
// the same scenario and seed, which the bounded one must equal except that the off-law's
// survivors at the window's edge go to coll, counted as pruned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "abstraction/mdp_builder.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "abstraction/window_gap.h"
#include "common/input_error.h"
#include "scenario_fixtures.h"

namespace tradeoff {
namespace {

BuildOptions quiet(std::uint64_t particles, unsigned threads = 1) {
  BuildOptions o;
  o.particles = particles;
  o.threads = threads;
  o.show_progress = false;
  return o;
}

std::string json_text(const TriangularMdp& mdp) {
  std::ostringstream out;
  write_mdp_json(mdp, out);
  return out.str();
}

std::string shipped(const std::string& name) { return std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

const char* kShipped[] = {"tiny", "unicycle-open", "unicycle-narrow", "unicycle-winding", "rover", "hardware-ipc",
                          "hardware-ipc2"};

AbstractionWindow offset_window(int k) {
  AbstractionWindow w;
  w.mode = AbstractionWindow::Mode::offset;
  w.max_offset = k;
  return w;
}

AbstractionWindow auto_window(double epsilon) {
  AbstractionWindow w;
  w.mode = AbstractionWindow::Mode::automatic;
  w.epsilon = epsilon;
  return w;
}

std::uint64_t count_to(const Choice& c, StateId s) {
  for (const Transition& t : c.transitions)
    if (t.target == s) return t.count;
  return 0;
}

const Choice& off_choice(const MdpState& s) {
  for (const Choice& c : s.choices)
    if (c.action == Action::off) return c;
  throw std::logic_error("no off choice");
}

// The bounded MDP is the full one with every edge redirected: same built states, same choices
// (rewards, spread aside, and counts), and at an edge the full MDP's survivors pruned into coll.
// `inside(i, j)` says which states the window keeps.
template <class Inside>
void expect_full_mdp_redirected(const TriangularMdp& full, const TriangularMdp& bounded, Inside inside) {
  ASSERT_EQ(full.state_count(), bounded.state_count());
  const int n = full.waypoints();
  for (int j = 0; j <= n; ++j)
    for (int i = j; i <= n; ++i) {
      const StateId s = full.decision_state(i, j);
      const MdpState &f = full.state(s), &b = bounded.state(s);
      SCOPED_TRACE("s_" + std::to_string(i) + "^" + std::to_string(j));
      if (!inside(i, j)) {
        EXPECT_FALSE(b.built);
        EXPECT_EQ(b.reached, 0u);
        for (const Choice& c : b.choices) {
          ASSERT_EQ(c.transitions.size(), 1u);
          EXPECT_EQ(c.transitions[0].target, bounded.coll());
          EXPECT_EQ(c.energy_j, 0.0);
        }
        continue;
      }
      EXPECT_TRUE(b.built);
      EXPECT_EQ(b.reached, f.reached);
      ASSERT_EQ(b.choices.size(), f.choices.size());
      for (std::size_t k = 0; k < f.choices.size(); ++k) {
        const Choice &fc = f.choices[k], &bc = b.choices[k];
        EXPECT_EQ(bc.action, fc.action);
        EXPECT_EQ(bc.energy_j, fc.energy_j);
        EXPECT_EQ(bc.energy_loc_j, fc.energy_loc_j);
        EXPECT_EQ(bc.duration_s, fc.duration_s);
        const bool edge = fc.action == Action::off && f.reached > 0 && i < n && !inside(i + 1, j);
        if (edge) {
          const std::uint64_t survivors = count_to(fc, full.decision_state(i + 1, j));
          EXPECT_EQ(bc.pruned, survivors);
          EXPECT_EQ(count_to(bc, bounded.coll()), full.particles());
        } else {
          EXPECT_EQ(bc.pruned, 0u);
          ASSERT_EQ(bc.transitions.size(), fc.transitions.size());
          for (std::size_t t = 0; t < fc.transitions.size(); ++t) {
            EXPECT_EQ(bc.transitions[t].target, fc.transitions[t].target);
            EXPECT_EQ(bc.transitions[t].count, fc.transitions[t].count);
          }
        }
      }
    }
}

TEST(BoundedWindow, WindowCoveringEveryStateGivesTheFullMdpByteForByte) {
  for (const char* name : kShipped) {
    SCOPED_TRACE(name);
    const Scenario sc = load_scenario(shipped(name));
    const TriangularMdp full = build_mdp(sc, quiet(60, 2));
    BuildOptions k = quiet(60, 2);
    k.window = offset_window(sc.waypoint_count());
    const TriangularMdp covered = build_mdp(sc, k);
    EXPECT_FALSE(is_bounded(covered));
    EXPECT_EQ(json_text(covered), json_text(full));
    // An automatic window whose threshold no surviving fraction falls below prunes nothing either.
    k.window = auto_window(1e-300);
    EXPECT_EQ(json_text(build_mdp(sc, k)), json_text(full));
  }
}

TEST(BoundedWindow, OffsetWindowKeepsTheBandAndRedirectsItsEdges) {
  const Scenario sc = load_scenario(shipped("tiny"));
  const TriangularMdp full = build_mdp(sc, quiet(400));
  for (int k = 1; k <= 3; ++k) {
    SCOPED_TRACE("K = " + std::to_string(k));
    BuildOptions o = quiet(400, 2);
    o.window = offset_window(k);
    const TriangularMdp bounded = build_mdp(sc, o);
    EXPECT_TRUE(bounded.check().empty());
    EXPECT_FALSE(bounded.structure_defect().has_value());
    EXPECT_EQ(bounded.provenance().window, std::to_string(k));
    expect_full_mdp_redirected(full, bounded, [k](int i, int j) { return i - j <= k; });
    // Built: the band i - j <= K of the triangle.
    const int n = sc.waypoint_count();
    std::size_t band = 0;
    for (int i = 0; i <= n; ++i) band += static_cast<std::size_t>(std::min(i, k) + 1);
    EXPECT_EQ(built_state_count(bounded), band + 3);
  }
}

TEST(BoundedWindow, AutomaticWindowStopsWhereTheOffBeliefsSurvivingFractionFallsBelowEpsilon) {
  // Winding's off-belief loses particles at its corners before it dies at a wall: at 0.9 some
  // diagonals stop early (the shipped scenarios' off-beliefs mostly die whole, which prunes nothing).
  const Scenario sc = load_scenario(shipped("unicycle-winding"));
  const TriangularMdp full = build_mdp(sc, quiet(300, 2));
  const double epsilon = 0.9;
  BuildOptions o = quiet(300, 2);
  o.window = auto_window(epsilon);
  const TriangularMdp bounded = build_mdp(sc, o);
  EXPECT_FALSE(bounded.structure_defect().has_value());
  // Independently, from the full MDP: s_i^j is kept while the product of the off-laws' survival
  // fractions from s_j^j to it stays >= epsilon, or the off-belief died out (no mass to prune).
  const int n = full.waypoints();
  std::vector<std::vector<bool>> keep(static_cast<std::size_t>(n + 1), std::vector<bool>(static_cast<std::size_t>(n + 1)));
  std::size_t pruned_edges = 0;
  for (int j = 0; j <= n; ++j) {
    double surviving = 1.0;
    bool inside = true;
    for (int i = j; i <= n; ++i) {
      keep[i][j] = inside;
      if (!inside || i == n) continue;
      const StateId s = full.decision_state(i, j);
      if (full.state(s).reached == 0) continue;
      const std::uint64_t k = count_to(off_choice(full.state(s)), full.decision_state(i + 1, j));
      surviving *= static_cast<double>(k) / static_cast<double>(full.particles());
      if (k > 0 && surviving < epsilon) {
        inside = false;
        ++pruned_edges;
      }
    }
  }
  ASSERT_GT(pruned_edges, 0u) << "the test needs a window that prunes";
  EXPECT_EQ(pruned_choice_count(bounded), pruned_edges);
  expect_full_mdp_redirected(full, bounded, [&](int i, int j) { return bool(keep[i][j]); });
  EXPECT_EQ(bounded.provenance().window, "auto");
  EXPECT_EQ(bounded.provenance().window_epsilon, epsilon);
}

TEST(BoundedWindow, BoundedMdpIsIdenticalForAnyThreadCount) {
  const Scenario sc = load_scenario(shipped("unicycle-winding"));
  BuildOptions o = quiet(200, 1);
  o.window = auto_window(0.9);
  const TriangularMdp first = build_mdp(sc, o);
  ASSERT_TRUE(is_bounded(first));
  const std::string one = json_text(first);
  o.threads = 2;
  EXPECT_EQ(json_text(build_mdp(sc, o)), one);
  o.threads = 5;
  EXPECT_EQ(json_text(build_mdp(sc, o)), one);
}

// Every deterministic schedule of a bounded tiny MDP, enumerated: the worst-case gap is the
// largest mass any of them sends beyond the window, and each one's gap is the flow into the
// states not built, computed on the full MDP.
TEST(BoundedWindow, GapIsTheFlowIntoTheStatesNotBuiltAndTheWorstCaseIsTheMaximumOverAllSchedules) {
  const Scenario sc = load_scenario(shipped("tiny"));
  const TriangularMdp full = build_mdp(sc, quiet(300));
  BuildOptions o = quiet(300);
  o.window = offset_window(1);
  const TriangularMdp bounded = build_mdp(sc, o);
  std::vector<StateId> free_states;  // built decision states with two choices
  for (StateId s = 0; s < bounded.state_count(); ++s)
    if (bounded.state(s).built && bounded.state(s).choices.size() > 1) free_states.push_back(s);
  ASSERT_LE(free_states.size(), 20u);
  double most = 0.0;
  for (std::uint32_t bits = 0; bits < (1u << free_states.size()); ++bits) {
    std::vector<std::uint8_t> choice(bounded.state_count(), 0);
    for (std::size_t b = 0; b < free_states.size(); ++b) choice[free_states[b]] = (bits >> b) & 1u;
    // The flow of the full MDP under the same schedule into states beyond the window.
    std::vector<double> flow(full.state_count(), 0.0);
    flow[full.initial()] = 1.0;
    double beyond = 0.0;
    for (StateId s = 0; s < full.state_count(); ++s) {
      if (flow[s] == 0.0 || full.state(s).kind != StateKind::decision) continue;
      if (!bounded.state(s).built) {
        beyond += flow[s];
        continue;
      }
      for (const Transition& t : full.state(s).choices[choice[s]].transitions) flow[t.target] += flow[s] * t.probability;
    }
    const double gap = pruned_mass(bounded, choice);
    EXPECT_NEAR(gap, beyond, 1e-12);
    most = std::max(most, gap);
  }
  EXPECT_GT(most, 0.0);
  EXPECT_NEAR(worst_case_pruned_mass(bounded), most, 1e-12);
  EXPECT_EQ(worst_case_pruned_mass(full), 0.0);
}

TEST(BoundedWindow, MdpJsonKeepsTheWindowAndRefusesMassIntoAStateNotBuilt) {
  const Scenario sc = load_scenario(shipped("tiny"));
  BuildOptions o = quiet(100);
  o.window = offset_window(2);
  const TriangularMdp bounded = build_mdp(sc, o);
  const std::string text = json_text(bounded);
  EXPECT_NE(text.find("\"version\": 3"), std::string::npos);
  EXPECT_NE(text.find("\"worst_gap\""), std::string::npos);
  std::istringstream in(text);
  const TriangularMdp back = read_mdp_json(in, "mdp.json");
  EXPECT_EQ(json_text(back), text);
  EXPECT_EQ(pruned_choice_count(back), pruned_choice_count(bounded));

  // A transition into s_3^0, which is not built, is refused with its place in the file.
  TriangularMdp bad = bounded;
  const StateId edge = bad.decision_state(2, 0);
  for (Choice& c : bad.state(edge).choices)
    if (c.action == Action::off) {
      c.transitions = {Transition{bad.decision_state(3, 0), c.pruned, 0.0},
                       Transition{bad.coll(), bad.particles() - c.pruned, 0.0}};
      c.pruned = 0;
      c.spread.reset();
    }
  std::istringstream bad_in(json_text(bad));
  try {
    read_mdp_json(bad_in, "mdp.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not built"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("states[" + std::to_string(edge) + "]"), std::string::npos) << e.what();
  }
  // Pruned particles on an `on` choice are refused.
  TriangularMdp bad_on = bounded;
  for (Choice& c : bad_on.state(bad_on.decision_state(1, 1)).choices)
    if (c.action == Action::on) c.pruned = 1;
  ASSERT_TRUE(bad_on.structure_defect().has_value());
  EXPECT_NE(bad_on.structure_defect()->problem.find("pruned"), std::string::npos);
}

TEST(BoundedWindow, ScenarioFieldsAreValidatedWithTheirLine) {
  using testing::scenario_yaml;
  EXPECT_EQ(load_scenario_text(scenario_yaml({{"abstraction", "{particles: 10, window: 4}"}}), "s.yaml").window.max_offset, 4);
  const Scenario a = load_scenario_text(scenario_yaml({{"abstraction", "{window: auto, window_epsilon: 0.01}"}}), "s.yaml");
  EXPECT_EQ(a.window.mode, AbstractionWindow::Mode::automatic);
  EXPECT_EQ(a.window.epsilon, 0.01);
  EXPECT_EQ(load_scenario_text(scenario_yaml({{"abstraction", "{window: full}"}}), "s.yaml").window.mode,
            AbstractionWindow::Mode::full);
  for (const std::string bad : {"{window: 0}", "{window: -2}", "{window: wide}", "{window: [3]}",
                                "{window: 4, window_epsilon: 0.1}", "{window: auto, window_epsilon: 1.5}",
                                "{window: auto, window_epsilon: 0}"}) {
    SCOPED_TRACE(bad);
    try {
      load_scenario_text(scenario_yaml({{"abstraction", bad}}), "s.yaml");
      FAIL() << "expected an InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("s.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("abstraction.window"), std::string::npos) << what;
      EXPECT_NE(what.find("s.yaml:19:"), std::string::npos) << what;  // the abstraction line
    }
  }
}

TEST(BoundedWindow, CommandLineWindowIsParsedAndChecked) {
  EXPECT_EQ(parse_window("full").mode, AbstractionWindow::Mode::full);
  EXPECT_EQ(parse_window("auto").mode, AbstractionWindow::Mode::automatic);
  EXPECT_EQ(parse_window("12").max_offset, 12);
  for (const char* bad : {"0", "-1", "1e3", "", "9999999", "auto2"}) EXPECT_THROW(parse_window(bad), InputError) << bad;
  const Scenario sc = load_scenario(shipped("tiny"));
  BuildOptions o = quiet(10);
  o.window_epsilon = 0.1;  // without an automatic window
  EXPECT_THROW(check_build_memory(sc, o), InputError);
  o.window = auto_window(1e-3);
  EXPECT_NO_THROW(check_build_memory(sc, o));
  EXPECT_EQ(resolve_window(sc, o).epsilon, 0.1);
}

}  // namespace
}  // namespace tradeoff
