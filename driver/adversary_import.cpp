// The checks run on the parsed file (driver/prism_explicit_files.h) before the mapping of
// driver/prism_strategy.h, so that every mismatch is reported with its line.
#include "driver/adversary_import.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "common/input_error.h"
#include "exporters/text_format.h"
#include "solver/off_path.h"

namespace tradeoff {
namespace {

std::string state_text(const TriangularMdp& mdp, StateId s) {
  const MdpState& st = mdp.state(s);
  switch (st.kind) {
    case StateKind::coll: return fmt::format("{} (COLL)", s);
    case StateKind::targ: return fmt::format("{} (TARG)", s);
    case StateKind::free: return fmt::format("{} (FREE)", s);
    case StateKind::decision: break;
  }
  return mdp.is_triangular() ? fmt::format("{} ({})", s, mdp.state_label(s)) : std::to_string(s);
}

std::string offered(const TriangularMdp& mdp, const MdpState& st) {
  std::string names;
  for (const Choice& c : st.choices) names += (names.empty() ? "" : ", ") + exporters::prism_action_name(mdp, c);
  return names.empty() ? "none" : names;
}

std::string with_hint(const std::string& text, const std::string& hint) {
  return hint.empty() ? text : text + "; " + hint;
}

// The files are the user's, not PRISM's output of a run of ours: a missing one is bad input.
void require_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path, 0, what, "not found");
}

// A states file saying PRISM's index k is our state k.
StatesFile identity_states(std::uint64_t count) {
  StatesFile states;
  states.variables = {"s"};
  for (std::uint64_t k = 0; k < count; ++k) states.values.push_back({std::to_string(k)});
  return states;
}

}  // namespace

void check_adversary_against_mdp(const TriangularMdp& mdp, const AdversaryFile& adversary,
                                 const std::string& adversary_path, const StatesFile& states,
                                 const std::string& states_path, const std::string& hint) {
  // Rejects an adversary without actions (value-iteration export) with its line, as the mapping does.
  action_distributions(adversary, adversary_path);
  if (states.values.size() != adversary.state_count) {
    throw InputError(adversary_path, 1, "header",
                     fmt::format("{} states, but the states file {} lists {}", adversary.state_count,
                                 states_path, states.values.size()));
  }
  const long long sink = static_cast<long long>(mdp.state_count());
  auto our_state = [&](std::uint64_t index, int line) {
    const long long s = states.integer(index, "s", states_path);
    if (s < 0 || s > sink) {
      throw InputError(adversary_path, line, "state",
                       with_hint(fmt::format("PRISM state {} is s={}, which does not exist in the MDP "
                                             "({} states, s={} being model.prism's SINK)",
                                             index, s, mdp.state_count(), sink),
                                 hint));
    }
    return s;
  };
  // pi(a | s) before normalization: the total weight of each (state, action).
  std::map<std::pair<std::uint64_t, std::string>, double> weight;
  std::map<std::uint64_t, std::pair<double, int>> state_total;  // weight, first line
  std::set<std::tuple<std::uint64_t, std::uint64_t, std::string>> seen;
  for (const AdversaryTransition& t : adversary.transitions) {
    if (!seen.insert({t.source, t.target, t.action}).second) {
      throw InputError(adversary_path, t.line, "transition",
                       fmt::format("a second line for {} -> {} under '{}'", t.source, t.target, t.action));
    }
    weight[{t.source, t.action}] += t.probability;
    auto [it, fresh] = state_total.try_emplace(t.source, 0.0, t.line);
    it->second.first += t.probability;
  }
  for (const AdversaryTransition& t : adversary.transitions) {
    const long long s = our_state(t.source, t.line);
    if (s == sink) continue;  // SINK's loop: only in model.prism
    const MdpState& st = mdp.state(static_cast<StateId>(s));
    const Choice* choice = nullptr;
    for (const Choice& c : st.choices)
      if (t.action == exporters::prism_action_name(mdp, c)) choice = &c;
    if (!choice) {
      throw InputError(adversary_path, t.line, "action",
                       with_hint(fmt::format("state {} does not offer action '{}' (it offers {})",
                                             state_text(mdp, static_cast<StateId>(s)), t.action, offered(mdp, st)),
                                 hint));
    }
    long long d = our_state(t.target, t.line);
    // model.prism sends the absorbing states' `stay` to SINK; the MDP loops on the state itself.
    if (d == sink && st.kind != StateKind::decision) d = s;
    double expected = -1.0;
    if (d != sink)
      for (const Transition& tr : choice->transitions)
        if (tr.target == static_cast<StateId>(d)) expected = tr.probability;
    const std::string where = fmt::format("state {} under '{}'", state_text(mdp, static_cast<StateId>(s)), t.action);
    if (expected < 0.0) {
      throw InputError(adversary_path, t.line, "transition",
                       with_hint(fmt::format("{} has no transition to PRISM state {} (s={})", where, t.target, d),
                                 hint));
    }
    const double chosen = weight[{t.source, t.action}];
    const double got = chosen > 0.0 ? t.probability / chosen : 0.0;
    if (std::abs(got - expected) > kAdversaryTransitionRelativeTolerance * expected) {
      throw InputError(adversary_path, t.line, "probability",
                       with_hint(fmt::format("{} goes to {} with probability {:.6g} in the MDP, but this "
                                             "line gives {:.6g} of the action's weight {:.6g}",
                                             where, state_text(mdp, static_cast<StateId>(d)), expected, got,
                                             chosen),
                                 hint));
    }
  }
  // A state that takes one action is deterministic there whatever its lines' sum: PRISM's LP
  // export wrote one such state's unnormalized occupation measure (lines of 35023.9 and 671.066 for
  // a choice of 0.9812 and 0.0188, on the delivery rover), and the lines' ratios are checked above.
  // A state that mixes actions must sum to 1: its weights are the mixture.
  std::map<std::uint64_t, int> actions_of;
  for (const auto& [key, w] : weight) ++actions_of[key.first];
  for (const auto& [index, total] : state_total) {
    if (actions_of[index] == 1) continue;
    if (std::abs(total.first - 1.0) > kAdversaryWeightSumTolerance) {
      throw InputError(adversary_path, total.second, "probability",
                       fmt::format("the lines of PRISM state {} sum to {:.9g}, not 1 (each line is the "
                                   "probability of the action times that of the transition)",
                                   index, total.first));
    }
  }
}

ImportedAdversary import_adversary(const TriangularMdp& mdp, const std::string& adversary_path,
                                   const std::string& states_path) {
  require_file(adversary_path, "adversary");
  if (!states_path.empty()) require_file(states_path, "states");
  AdversaryFile adversary;
  try {
    adversary = read_adversary(adversary_path);
  } catch (const InputError& e) {
    throw InputError(e.file(), e.line(), e.field(),
                     e.problem() + " (is this an adversary written by PRISM's -exportadv?)");
  }
  ImportedAdversary result;
  StatesFile states;
  std::string hint;
  if (!states_path.empty()) {
    states = read_states(states_path);
    result.mapping = "PRISM's indices mapped through " + states_path;
    hint = fmt::format("is the adversary from a run on this MDP's model, with {} from the same run?", states_path);
  } else {
    const std::uint64_t n = mdp.state_count();
    if (adversary.state_count != n && adversary.state_count != n + 1) {
      throw InputError(adversary_path, 1, "header",
                       fmt::format("{} states, but the MDP has {} ({} in model.prism, with SINK): the "
                                   "adversary is of another model (P objectives give a product model's "
                                   "indices; use the reward-only query, model.props property 5), or PRISM "
                                   "numbered only the states it reached: give the -exportstates file of the "
                                   "same run with --adversary-states",
                                   adversary.state_count, n, n + 1));
    }
    states = identity_states(adversary.state_count);
    result.mapping = adversary.state_count == n ? "PRISM's indices taken as state ids (explicit files)"
                                                : "PRISM's indices taken as state ids (model.prism, SINK last)";
    hint = "the adversary is of another model, or PRISM numbered only the states it reached (give the "
           "-exportstates file of the same run with --adversary-states)";
  }
  const std::string states_name = states_path.empty() ? "(state ids)" : states_path;
  check_adversary_against_mdp(mdp, adversary, adversary_path, states, states_name, hint);
  result.strategy = policy_from_adversary(mdp, adversary, adversary_path, states, states_name);
  result.strategy.policy = with_canonical_off_path(mdp, result.strategy.policy);
  return result;
}

}  // namespace tradeoff
