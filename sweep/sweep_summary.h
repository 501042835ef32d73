// The summary of a sweep, rebuilt from its design directories: one row per planned design
// (finished, failed or not run), which designs dominate which under the requirements, and the
// files OUT/sweep.csv, OUT/sweep.json and OUT/sweep.md (docs/sweep-format.md, "Outputs").
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sweep/design_plan.h"
#include "sweep/design_result.h"

namespace tradeoff::sweep {

enum class DesignStatus { done, failed, not_run };
const char* design_status_name(DesignStatus s);  // "done", "failed", "not run"

struct SweepRow {
  const Design* design = nullptr;
  DesignStatus status = DesignStatus::not_run;
  std::optional<DesignResult> result;  // when done
  std::string failure;                 // when failed: what happened
  std::string log;                     // when failed: the log to read, relative to OUT
};

// Design a dominates design b under the requirements when both are finished, a meets them, and a
// is at least as good in all of (min E_energy meeting them, max P_targ and min P_coll under the
// others) and better in one; a design that meets them dominates every finished one that does not.
// "computer = IPC2, localization_module.on_power_w = 4": a design's parameters for people.
std::string parameters_text(const SweepPlan& plan, const Design& d);

bool dominates_under_requirements(const DesignResult& a, const DesignResult& b);

struct SweepSummary {
  const SweepPlan* plan = nullptr;
  std::vector<SweepRow> rows;                       // plan order
  std::vector<std::vector<std::size_t>> dominated_by;  // per row, the rows dominating it
  std::vector<std::size_t> ranking;  // the feasible rows, cheapest first (ties: plan order)
  // The common reference of sweep.md's savings: among the rows meeting the requirements, the one
  // whose sigma_on uses the least E_energy (ties: plan order); none without such a row.
  std::optional<std::size_t> reference;
  std::size_t done() const;
  std::size_t failed() const;
};
SweepSummary summarize_sweep(const SweepPlan& plan, std::vector<SweepRow> rows);

void write_sweep_csv(const SweepSummary& s, std::ostream& out);
void write_sweep_json(const SweepSummary& s, std::ostream& out);
std::string sweep_markdown(const SweepSummary& s, const std::vector<std::string>& figures);

}  // namespace tradeoff::sweep
