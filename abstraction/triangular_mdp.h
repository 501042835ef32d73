// TriangularMdp: the finite MDP the abstraction builds (DESIGN.md "The abstraction"): states
// s_i^{j,m} (decision point i, last localized at waypoint j, by module m) plus absorbing coll,
// targ, free. With one localization module it is the paper's s_i^j.
// Solver, exporters and driver read it; it holds no Eigen types and no simulation state.
// Transition probabilities are exact: counts k out of `particles()`.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tradeoff {

enum class Action { on, off, sbo, end, stay };

// "on", "off", "sbo", "end", "stay" (stay = the self-loop of an absorbing state).
const char* action_name(Action a);
std::optional<Action> action_from_name(const std::string& name);

using StateId = std::uint32_t;

// A localization module's name as actions and files carry it: a letter, then letters, digits or
// '_' (so that "on_NAME" is a PRISM action and "on:NAME" a label nobody has to quote).
bool is_module_name(const std::string& name);

struct Transition {
  StateId target;
  // Triangular MDPs: count of the N particles, probability == count / N (exact in the files).
  // General MDPs read from explicit files: count = 0 and only probability is meaningful.
  std::uint64_t count;
  double probability;
};

// The rewards' spread over the particles of one choice, which the error bars of a prediction need
// (docs/uncertainty.md): a reward's sampling error depends on how it varies between particles and
// on how that variation lines up with where the particles went.
struct RewardSpread {
  // outcome_mean[t][r]: the mean of reward r (energy_j, energy_loc_j, duration_s) over the
  // particles that took transitions[t].
  std::vector<std::array<double, 3>> outcome_mean;
  // within_sd[r]: the standard deviation of reward r around its outcome's mean, pooled over all N
  // particles: sqrt((1/N) sum_t sum_{p in t} (c_p - outcome_mean[t][r])^2).
  std::array<double, 3> within_sd{};
  // range[r]: the most of reward r one particle can accrue in this choice (its laws' fixed steps
  // or timeouts at the highest power): the range the robust bounds assume.
  std::array<double, 3> range{};
};

// One state-action pair. Rewards are expectations over the N particles leaving the state of
// what they accrue until the next decision point or their collision (eq. (mdpCost), refined).
struct Choice {
  Action action;
  std::vector<Transition> transitions;  // sorted by target, counts sum to particles
  double energy_j = 0.0;                // everything: base power + localization bracket
  double energy_loc_j = 0.0;            // the localization bracket only (eq. (eloc))
  double duration_s = 0.0;
  // Of the particles this choice sends to coll, how many survived the law and went there only
  // because the state they reached lies beyond the bounded window (docs/semantics.md "Bounded
  // window"). Their probability mass, pruned / N, is the gap the bound allows. 0 in full MDPs.
  std::uint64_t pruned = 0;
  // Written by the abstraction for every choice with a non-zero reward; absent in MDPs read from
  // version-1 mdp.json or from explicit files, whose rewards then have no error bar.
  std::optional<RewardSpread> spread{};
  // The localization module that on and sbo switch on (0..K-1, docs/semantics.md "Several
  // localization modules"); 0 for every other action, and for every action of a one-module MDP.
  int module = 0;
};

// A choice's three rewards in RewardSpread's order: energy_j, energy_loc_j, duration_s.
inline std::array<double, 3> choice_rewards(const Choice& c) { return {c.energy_j, c.energy_loc_j, c.duration_s}; }
// True when the choice costs something: the choices whose spread the error bars need.
inline bool has_rewards(const Choice& c) { return c.energy_j != 0.0 || c.energy_loc_j != 0.0 || c.duration_s != 0.0; }

enum class StateKind { decision, coll, targ, free };

struct MdpState {
  StateKind kind = StateKind::decision;
  int i = 0;  // decision point (waypoint index), 0..n; -1 for absorbing states
  int j = 0;  // last localized at waypoint j, 0..i; -1 for absorbing states
  std::vector<Choice> choices;
  // Particles (of N) that reached this state in the abstraction; 0 means unreachable, and then
  // every action goes to coll with probability 1 at cost 0.
  std::uint64_t reached = 0;
  // False for the states s_i^j beyond the bounded window: never simulated, reached by no
  // transition, laid out as unreachable states so that the triangle keeps its indices.
  bool built = true;
  // The module that localized the robot at waypoint j (0..K-1) when j >= 1; 0 for j = 0 (the
  // start, where the robot is localized by no module) and for the absorbing states.
  int m = 0;
};

// Facts about how the MDP was made, carried into every exported file's header.
struct MdpProvenance {
  std::string scenario_name;
  std::string scenario_hash;  // hex digest of the scenario file's bytes
  std::uint64_t seed = 0;
  std::string tool_version;
  std::vector<double> law_duration_s;  // Delta t_i for i = 1..n (index 0 is law 1)
  std::uint64_t timeouts = 0;          // particles whose on-law hit timeout_s
  // The window the abstraction was bounded by ("full", "K" or "auto") and auto's epsilon; it is
  // recorded only when some state was left unbuilt, so that unbounded MDPs keep their files.
  std::string window = "full";
  double window_epsilon = 0.0;
};

// The first rule of docs/mdp-format.md an MDP breaks: where (state index, choice index or -1,
// transition index or -1) and what.
struct MdpDefect {
  StateId state = 0;
  int choice = -1;
  int transition = -1;
  std::string problem;
};

// Largest magnitude a reward (J or s) may have: beyond it sums over a schedule lose every
// digit and the hull of the front (Qhull) cannot be computed. docs/mdp-format.md states it.
inline constexpr double kMaxRewardMagnitude = 1e12;

class TriangularMdp {
 public:
  TriangularMdp() = default;
  // An MDP with the triangular state space for n waypoints and one state s_i^{j,m} per module m
  // for j >= 1 (module_names: one per module, identifiers; empty for one unnamed module), no
  // choices yet.
  TriangularMdp(int n_waypoints, std::uint64_t particles, std::vector<std::string> module_names = {});

  int waypoints() const { return n_; }
  // K, the localization modules (1 for a general MDP).
  int modules() const { return modules_; }
  // Their names, one per module; empty for a one-module MDP whose module has no name.
  const std::vector<std::string>& module_names() const { return module_names_; }
  // The name an action carries in every file and table: "on", "off", "sbo", "end", "stay", and
  // with two or more modules "on:NAME" and "sbo:NAME" (a one-module MDP keeps the paper's names).
  std::string action_label(const Choice& c) const;
  // The choice's action and module for such a label; nullopt if the label names no action or no
  // module of this MDP.
  std::optional<std::pair<Action, int>> parse_action_label(const std::string& label) const;
  std::uint64_t particles() const { return particles_; }
  std::size_t state_count() const { return states_.size(); }
  std::size_t choice_count() const;

  // Index of s_i^{j,m}: row i holds s_i^0 and then s_i^{j,m} for j = 1..i, m = 0..K-1, so the
  // index is i + K i(i-1)/2 + (j = 0 ? 0 : 1 + (j-1) K + m); with one module i(i+1)/2 + j.
  // Absorbing states follow the triangle. m is ignored (must be 0) for j = 0.
  StateId decision_state(int i, int j, int m = 0) const;
  // "s_i^j", or "s_i^j,NAME" for j >= 1 in an MDP with two or more modules; "coll", "targ",
  // "free"; "state K" in a general MDP.
  std::string state_label(StateId s) const;
  // The absorbing states; for a general MDP without such a state these return state_count().
  StateId coll() const { return coll_; }
  StateId targ() const { return targ_; }
  StateId free() const { return free_; }
  StateId initial() const { return initial_; }

  const MdpState& state(StateId s) const { return states_.at(s); }
  MdpState& state(StateId s) { return states_.at(s); }
  const std::vector<MdpState>& states() const { return states_; }

  MdpProvenance& provenance() { return provenance_; }
  const MdpProvenance& provenance() const { return provenance_; }

  // Checks the invariants every consumer relies on (counts sum to N, targets in range,
  // transitions only to larger state indices or to self-loops of absorbing states); returns the
  // first violation, empty if none.
  std::string check() const;

  // The structural rules of docs/mdp-format.md that a file read back must keep (the readers
  // call it; hand-made MDPs in tests need not). Triangular: each state offers exactly the
  // actions of its place in the triangle (on/off at s_i^i, off and maybe sbo at s_i^j, j < i,
  // end at s_n^j, one stay self-loop at coll/targ/free), each action at most once, and every
  // transition goes where that action can go (so the MDP is acyclic); unreachable states send
  // everything to coll at cost 0; rewards are >= 0, at most kMaxRewardMagnitude, and 0 on stay and
  // end. General: a self-loop only as the one choice of a state (a sink, at cost 0), no other
  // cycle, rewards in range.
  std::optional<MdpDefect> structure_defect() const;

  // A general acyclic MDP (e.g. read from PRISM explicit files) has no triangle: states are
  // given directly, coll/targ/free are the states whose kind says so (each at most one), and
  // waypoints() is -1. Transition counts are 0 there; use Transition::probability.
  static TriangularMdp general(std::vector<MdpState> states, StateId initial_state);
  bool is_triangular() const { return n_ >= 0; }

 private:
  std::size_t triangle_size() const { return row_offset(n_ + 1); }
  // Index of s_i^0, the first state of row i.
  std::size_t row_offset(int i) const {
    const auto ii = static_cast<std::size_t>(i);
    return ii + static_cast<std::size_t>(modules_) * ii * (ii == 0 ? 0 : ii - 1) / 2;
  }
  int n_ = 0;
  std::uint64_t particles_ = 1;
  int modules_ = 1;
  std::vector<std::string> module_names_;
  StateId initial_ = 0;
  StateId coll_ = 0, targ_ = 0, free_ = 0;
  std::vector<MdpState> states_;
  MdpProvenance provenance_;
};

}  // namespace tradeoff
