// Hand-built MDPs shared by the solver tests: a small builder for general MDPs, the 7-state
// MDP of the PRISM fixture tiny.nm, and brute-force enumeration of deterministic schedules.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/policy.h"

namespace tradeoff::test {

class GeneralMdpBuilder {
 public:
  StateId add_state(StateKind kind = StateKind::decision) {
    MdpState s;
    s.kind = kind;
    s.i = kind == StateKind::decision ? static_cast<int>(states_.size()) : -1;
    s.j = kind == StateKind::decision ? 0 : -1;
    s.reached = 1;
    states_.push_back(s);
    return static_cast<StateId>(states_.size() - 1);
  }
  // Absorbing: a `stay` self-loop.
  StateId add_absorbing(StateKind kind) {
    StateId s = add_state(kind);
    add_choice(s, Action::stay, {{s, 1.0}});
    return s;
  }
  void add_choice(StateId s, Action a, std::vector<std::pair<StateId, double>> targets, double energy_j = 0,
                  double energy_loc_j = 0, double duration_s = 0) {
    Choice c{a, {}, energy_j, energy_loc_j, duration_s};
    for (auto [t, p] : targets) c.transitions.push_back({t, 0, p});
    states_[s].choices.push_back(std::move(c));
  }
  TriangularMdp build(StateId initial = 0) const { return TriangularMdp::general(states_, initial); }

 private:
  std::vector<MdpState> states_;
};

// tiny.nm: s0 start (fast | safe), s1 (dash | careful), s2 (push | wait), s3 coll, s4 targ,
// s5 failed; s3..s5 step to the sink s6 (a decision state with a self-loop), as in the
// PRISM model, so reaching coll / targ counts the visit, not absorption.
inline TriangularMdp tiny_nm_mdp() {
  GeneralMdpBuilder b;
  for (int s = 0; s < 3; ++s) b.add_state();
  const StateId coll = b.add_state(StateKind::coll);
  const StateId targ = b.add_state(StateKind::targ);
  const StateId failed = b.add_state(StateKind::free);
  const StateId sink = b.add_state();
  // energy rewards; "time" goes into duration_s.
  b.add_choice(0, Action::on, {{1, 0.9}, {coll, 0.1}}, 1, 0, 1);        // fast
  b.add_choice(0, Action::off, {{2, 1.0}}, 3, 0, 2);                    // safe
  b.add_choice(1, Action::on, {{targ, 0.95}, {coll, 0.05}}, 1, 0, 1);   // dash
  b.add_choice(1, Action::off, {{targ, 0.99}, {failed, 0.01}}, 1.5, 0, 3);  // careful
  b.add_choice(2, Action::on, {{targ, 0.98}, {coll, 0.02}}, 2, 0, 1);   // push
  b.add_choice(2, Action::off, {{targ, 0.8}, {failed, 0.2}}, 0.5, 0, 4);  // wait
  for (StateId s : {coll, targ, failed}) b.add_choice(s, Action::end, {{sink, 1.0}});  // stop
  b.add_choice(sink, Action::stay, {{sink, 1.0}});
  return b.build(0);
}

// A triangular MDP with counts and spread (what the robust view needs), n = 1, N = 100: s_0^0 on (90 to s_1^1, 10 collide) / off (80 to s_1^0, 20 collide); end at
// s_1^0 (70 in the target), at s_1^1 (all 100 in the target).
inline TriangularMdp one_waypoint_counted_mdp() {
  TriangularMdp mdp(1, 100);
  const StateId s00 = mdp.decision_state(0, 0), s10 = mdp.decision_state(1, 0), s11 = mdp.decision_state(1, 1);
  auto tr = [](StateId t, std::uint64_t k) { return Transition{t, k, static_cast<double>(k) / 100.0}; };
  Choice on{Action::on, {tr(s11, 90), tr(mdp.coll(), 10)}, 20.0, 5.0, 2.0};
  on.spread = RewardSpread{{{20.0, 5.0, 2.0}, {20.0, 5.0, 2.0}}, {0.0, 0.0, 0.0}, {40.0, 10.0, 4.0}};
  Choice off{Action::off, {tr(s10, 80), tr(mdp.coll(), 20)}, 8.8, 0.0, 0.88};
  off.spread = RewardSpread{{{10.0, 0.0, 1.0}, {4.0, 0.0, 0.4}}, {1.0, 0.0, 0.1}, {20.0, 0.0, 2.0}};
  mdp.state(s00).choices = {on, off};
  mdp.state(s00).reached = 100;
  mdp.state(s10).choices = {Choice{Action::end, {tr(mdp.targ(), 70), tr(mdp.free(), 30)}}};
  mdp.state(s10).reached = 80;
  mdp.state(s11).choices = {Choice{Action::end, {tr(mdp.targ(), 100)}}};
  mdp.state(s11).reached = 90;
  for (StateId s : {mdp.coll(), mdp.targ(), mdp.free()}) mdp.state(s).choices = {Choice{Action::stay, {tr(s, 100)}}};
  return mdp;
}

// Every deterministic memoryless schedule (choice per state id), by odometer enumeration.
inline void for_each_deterministic(const TriangularMdp& mdp,
                                   const std::function<void(const std::vector<std::uint8_t>&)>& f) {
  std::vector<std::uint8_t> c(mdp.state_count(), 0);
  while (true) {
    f(c);
    std::size_t s = 0;
    for (; s < c.size(); ++s) {
      if (c[s] + 1u < mdp.state(static_cast<StateId>(s)).choices.size()) {
        ++c[s];
        break;
      }
      c[s] = 0;
    }
    if (s == c.size()) return;
  }
}

inline ObjectiveValues evaluate_choices(const TriangularMdp& mdp, const std::vector<std::uint8_t>& c) {
  return evaluate_policy(mdp, Policy::deterministic(mdp, c));
}

}  // namespace tradeoff::test
