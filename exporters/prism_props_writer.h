// Writes the property files a person runs by hand next to the exported models: model.props for
// PRISM (two-objective Pareto curves, constrained numerical queries, single-objective extremes)
// and model-games.props for PRISM-games (the paper's 3- and 4-objective Pareto sets). Syntax as
// accepted by PRISM 4.10 / PRISM-games 3.2; every property has a comment saying what it gives.
#pragma once

#include <iosfwd>
#include <string>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

struct PropertyOptions {
  // E_duration is an objective (the hardware scenarios): model-games.props gets the 4-objective set.
  // model.props has the duration properties whenever the MDP has durations (mdp_has_durations).
  bool duration_objective = false;
  double p_targ_min = 0.99;         // bounds of the constrained numerical queries
  double p_coll_max = 0.01;
};

// Some choice takes time: the "duration" reward structure of model.prism is not empty.
bool mdp_has_durations(const TriangularMdp& mdp);

// The waypoint k of model.props' example waypoint properties ("collision before waypoint k"):
// the middle of the mission, (n+1)/2.
int example_waypoint(const TriangularMdp& mdp);

void write_prism_props(const TriangularMdp& mdp, std::ostream& out, const PropertyOptions& options = {});
void write_prism_props(const TriangularMdp& mdp, const std::string& path, const PropertyOptions& options = {});
void write_games_props(const TriangularMdp& mdp, std::ostream& out, const PropertyOptions& options = {});
// model-sched.props: P=? and R=? queries of a fixed schedule (model-sched.prism, a DTMC).
void write_schedule_props(const TriangularMdp& mdp, std::ostream& out);
void write_games_props(const TriangularMdp& mdp, const std::string& path, const PropertyOptions& options = {});

}  // namespace tradeoff::exporters
