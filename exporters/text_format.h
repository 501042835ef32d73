// Number and name formatting shared by every exporter: the shortest decimal that reads back as
// the same double, exact k/N fractions, and human names of states (s_i^j, coll, targ, free).
// Pure functions; they keep all exported files deterministic and locale-independent.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

// Shortest decimal text that parses back to exactly `value` ("0.1", "1234.5", "1e-07").
std::string format_double(double value);

// Probability of one transition as PRISM model text: "k/N" for a triangular MDP (exact; "1" when
// k = N), else the shortest decimal of the stored probability.
std::string format_probability(const TriangularMdp& mdp, const Transition& t);

// "s_3^1", "coll", "targ", "free"; "state 7" for decision states of a general MDP; with two or
// more modules "s_3^1,lidar" for j >= 1 (the MDP's state_label).
std::string state_name(const TriangularMdp& mdp, StateId s);

// One-line description for comments: "decision point 3, last localized at waypoint 1" (with
// several modules "..., by lidar").
std::string state_description(const TriangularMdp& mdp, StateId s);

// True for a choice that is a single probability-1 self-loop (an absorbing state's `stay`).
bool is_self_loop(const Choice& c, StateId s);

// The PRISM action of a choice: the action's name ("on", "off", ...), and with two or more
// modules "on_NAME" / "sbo_NAME" (PRISM identifiers; the MDP's label "on:NAME" with '_' for ':').
std::string prism_action_name(const TriangularMdp& mdp, const Choice& c);

// PRISM action labels of a state's choices (prism_action_name), made unique with a
// "_<choice index>" suffix when two choices share a name (possible in general MDPs read from
// foreign explicit files), because PRISM rewards are attached by label.
std::vector<std::string> action_labels(const TriangularMdp& mdp, const MdpState& st);

// The PRISM constant naming an absorbing state ("COLL", "TARG", "FREE"); "" for a decision
// state. Updates such as (s'=COLL) read better than state numbers.
std::string state_constant_name(StateKind kind);

// "[on]" padded to six characters, so that the commands of a state line up.
std::string padded_action_label(const std::string& label);

// Where the MDP came from, as comment lines without the comment marker (scenario name and
// hash, particles, seed, tool version, law durations); no timestamps, so files are reproducible.
std::vector<std::string> provenance_lines(const TriangularMdp& mdp);

}  // namespace tradeoff::exporters
