// Writes the MDP as a PRISM model a person can read and load in the PRISM GUI: one variable s
// (our state index), a comment naming s_i^j above each
// state's commands, k/N probabilities, labels "coll"/"targ"/"free" and the reward structures.
// The same text as a one-player PRISM-games `smg` (player "robot") with PrismModelType::smg.
#pragma once

#include <iosfwd>
#include <string>

#include <vector>

#include "abstraction/triangular_mdp.h"
#include "exporters/fixed_schedule.h"

namespace tradeoff::exporters {

enum class PrismModelType { mdp, smg };

// Reward structures of the model: "energy" [J], "energy_loc" [J], "duration" [s] per
// state-action pair, and the one-shot "targ_r", "coll_r": 1 on the single step out of targ
// (coll) into an extra state SINK, which exists only in the PRISM model (not in the MDP nor in
// the explicit files) so that these totals equal P_targ and P_coll.
void write_prism_model(const TriangularMdp& mdp, std::ostream& out,
                       PrismModelType type = PrismModelType::mdp);
void write_prism_model(const TriangularMdp& mdp, const std::string& path,
                       PrismModelType type = PrismModelType::mdp);  // atomic

// model-sched.prism: the DTMC of model.prism with a schedule fixed (same states, labels, formulas
// and reward structures), for P=? / R=? queries of that schedule. selectable: `const int sched;`
// picks one of `schedules` (1-based; PRISM refuses other values); otherwise the one schedule given,
// with sched defined as 1. A randomized choice is one [mix] step of weighted probabilities and
// rewards. Throws std::invalid_argument on no schedule or one that does not fit the MDP.
void write_schedule_model(const TriangularMdp& mdp, const std::vector<FixedSchedule>& schedules, std::ostream& out,
                          bool selectable = true);

// The PRISM model has one more state than the MDP (SINK) when some absorbing state has a
// self-loop; SINK's index is then mdp.state_count().
bool prism_model_has_sink(const TriangularMdp& mdp);

}  // namespace tradeoff::exporters
