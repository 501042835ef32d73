// What a sweep keeps of one finished design: the answers under the sweep's requirements (exact
// LPs on the design's MDP), its reference schedules, front size and fidelity verdict. Written as
// OUT/designs/<id>/sweep-design.json once the design's `tradeoff run` has finished; its presence
// with the plan's key is what makes a design finished.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/query.h"
#include "sweep/design_plan.h"

namespace tradeoff::sweep {

inline constexpr const char* kDesignResultFile = "sweep-design.json";

// The design judged by the requirements.
struct RequirementAnswers {
  std::string requirements_text;  // which requirements these answer
  bool feasible = false;          // some schedule meets every requirement
  ObjectiveValues cheapest;       // min E_energy under the requirements (when feasible)
  // max P_targ under the requirements on the other objectives, min P_coll likewise; NaN when
  // those requirements alone cannot be met.
  double p_targ_max = 0.0;
  double p_coll_min = 0.0;
};
RequirementAnswers answer_requirements(const TriangularMdp& mdp, const std::vector<Constraint>& requirements,
                                       const std::string& requirements_text);

struct DesignResult {
  std::string id;
  std::string key;  // Design::key of the plan it was run for
  std::string scenario_name;
  RequirementAnswers answers;
  std::optional<ObjectiveValues> sigma_on, sigma_off;
  std::size_t vertices = 0;
  std::size_t fidelity_values = 0;        // predicted values the closed loop checked
  std::size_t fidelity_inconsistent = 0;  // of those, inconsistent with it (both errors counted)
  double wall_s = 0.0;  // the design's own run time; kept for timing, never in the summaries
};

// Reads OUT/designs/<id>/ (mdp.json, pareto.json, validation.json) after its run.
DesignResult evaluate_design(const std::string& design_dir, const Design& design, const SweepPlan& plan,
                             std::size_t max_memory_bytes);
void write_design_result(const DesignResult& r, const std::string& design_dir);
// nullopt when the file is missing or unreadable (the design then counts as not finished).
std::optional<DesignResult> read_design_result(const std::string& design_dir);

}  // namespace tradeoff::sweep
