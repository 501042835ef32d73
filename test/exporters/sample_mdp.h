// Hand-built MDPs for the exporter tests, small enough to check every number by hand.
// small_mdp(): n = 2 waypoints, N = 10 particles; every action kind (on, off, sbo, end, stay)
// and one state reached by no particle (s_2^1: s_1^1's `off` loses all 10 particles).
#pragma once

#include "abstraction/triangular_mdp.h"

namespace tradeoff::test {

inline Choice make_choice(Action a, std::vector<std::pair<StateId, std::uint64_t>> counts, double energy_j,
                          double energy_loc_j, double duration_s, std::uint64_t particles) {
  Choice c;
  c.action = a;
  for (auto [target, k] : counts)
    c.transitions.push_back(Transition{target, k, static_cast<double>(k) / static_cast<double>(particles)});
  c.energy_j = energy_j;
  c.energy_loc_j = energy_loc_j;
  c.duration_s = duration_s;
  return c;
}

inline TriangularMdp small_mdp() {
  const std::uint64_t N = 10;
  TriangularMdp m(2, N);
  const StateId s00 = m.decision_state(0, 0), s10 = m.decision_state(1, 0), s11 = m.decision_state(1, 1);
  const StateId s20 = m.decision_state(2, 0), s21 = m.decision_state(2, 1), s22 = m.decision_state(2, 2);
  const StateId coll = m.coll(), targ = m.targ(), free = m.free();
  auto st = [&](StateId s) -> MdpState& { return m.state(s); };
  st(s00).reached = N;
  st(s00).choices = {make_choice(Action::on, {{s11, 9}, {coll, 1}}, 520.5, 80.25, 10.0, N),
                     make_choice(Action::off, {{s10, 8}, {coll, 2}}, 168.1, 0.0, 4.0, N)};
  st(s10).reached = 8;
  st(s10).choices = {make_choice(Action::off, {{s20, 6}, {coll, 4}}, 210.0, 0.0, 5.0, N),
                     make_choice(Action::sbo, {{s22, 9}, {coll, 1}}, 333.3333333333333, 61.2, 7.25, N)};
  st(s11).reached = 9;
  st(s11).choices = {make_choice(Action::on, {{s22, 10}}, 400.0, 64.0, 8.0, N),
                     make_choice(Action::off, {{coll, 10}}, 0.1, 0.0, 0.001, N)};
  st(s20).reached = 6;
  st(s20).choices = {make_choice(Action::end, {{targ, 5}, {free, 5}}, 0.0, 0.0, 0.0, N)};
  st(s21).reached = 0;  // unreachable: its action goes to coll at cost 0
  st(s21).choices = {make_choice(Action::end, {{coll, 10}}, 0.0, 0.0, 0.0, N)};
  st(s22).reached = 10;
  st(s22).choices = {make_choice(Action::end, {{targ, 10}}, 0.0, 0.0, 0.0, N)};
  (void)free;
  MdpProvenance& p = m.provenance();
  p.scenario_name = "small-hand-built";
  p.scenario_hash = "0123456789abcdef";
  p.seed = 7;
  p.tool_version = "0.1.0";
  p.law_duration_s = {4.0, 5.0};
  return m;
}

}  // namespace tradeoff::test
