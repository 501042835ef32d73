// Writes the interval MDP of an abstraction (abstraction/interval_mdp.h) as a PRISM interval MDP,
// model-robust.prism, and its properties, model-robust.props: PRISM's robust operators (Pmaxmin,
// Pminmax, R{..}minmax) give the robust optima; a constant `sched` fixes one of the validated
// schedules, randomized ones too, and the same properties then give that schedule's guarantee.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "abstraction/interval_mdp.h"
#include "abstraction/triangular_mdp.h"
#include "exporters/fixed_schedule.h"

namespace tradeoff::exporters {

// sched = 0: every action is free (the interval MDP); sched = k >= 1: schedules[k-1] is taken,
// a randomized choice as an exact pick step before the action's interval step.
void write_robust_model(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules, std::ostream& out);
void write_robust_props(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules, std::ostream& out);
// Both files into out_dir, atomically; returns their paths.
std::vector<std::string> write_robust_files(const IntervalMdp& imdp, const std::vector<FixedSchedule>& schedules,
                                            const std::string& out_dir);

}  // namespace tradeoff::exporters
