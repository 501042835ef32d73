// The property strings the driver hands to PRISM (`-pf`), built from our objectives and
// queries over the reward structures the exporters write ("energy", "energy_loc", "duration",
// and the one-shot "targ_r", "coll_r" whose totals are P_targ and P_coll). Reward-only
// encodings keep PRISM's exported strategies on model states (no automaton product).
#pragma once

#include <string>
#include <vector>

#include "solver/objective.h"
#include "solver/query.h"

namespace tradeoff {

// The reward structure that measures `o` in the exported models.
const char* reward_structure(Objective o);

// PRISM-games' Pareto-set property, objectives in the given order:
// <<robot>> (R{"energy"}<=0 [ C ] & R{"targ_r"}>=0 [ C ] & ...). The bounds are placeholders
// (ignored by -pareto); the relation says which way each objective is better.
std::string games_pareto_property(const std::vector<Objective>& objectives,
                                  const std::string& player = "robot");

// PRISM's numerical multi-objective query for `query`:
// multi(R{"energy"}min=? [ C ], R{"targ_r"}>=0.99 [ C ], R{"coll_r"}<=0.01 [ C ]).
// A feasibility query (nothing optimized) becomes multi(c1, c2, ...) (a Boolean answer).
// Bounds are written as the shortest text that reads back exactly. Throws InputError (field `query`) if the
// query has no objective and no constraint.
std::string multi_query_property(const Query& query);

// PRISM's two-objective Pareto curve: multi(R{..}min=? [ C ], R{..}max=? [ C ]).
std::string pareto_curve_property(Objective first, Objective second);

}  // namespace tradeoff
