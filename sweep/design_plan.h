// A sweep's designs, planned before anything runs: each design's parameters, its scenario
// resolved from the base (YAML text, checked by the scenario loader) and the key that tells a
// finished design directory apart from a stale one. Also the plan's file, OUT/plan.json.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sweep/sweep_spec.h"

namespace tradeoff::sweep {

struct Design {
  std::string id;      // "d07" (the factorial's index) or the list's `id`
  std::size_t index = 0;
  // One label per SweepPlan::parameter_names entry: the axis's value, or the field's value.
  std::vector<std::string> parameters;
  std::string scenario_yaml;  // the resolved scenario
  // Fingerprint of the resolved scenario and of the run options that change results: a design
  // directory whose result file carries this key is finished and is not run again.
  std::string key;
  // Particles times (waypoints + 1), what the abstraction's time grows with: the local engine
  // starts the largest first. Known after planning, not kept in plan.json.
  double cost = 1.0;
};

struct SweepPlan {
  std::string name;
  std::string sweep_path;        // the sweep file
  std::string base_path;
  std::vector<std::string> parameter_names;  // the axes, or the fields the explicit designs set
  std::vector<bool> parameter_numeric;       // per parameter: every label is a number
  std::vector<Design> designs;
  std::vector<Constraint> requirements;
  std::string requirements_text;
  std::uint64_t runs = 0;
  double tradeoff_p_targ = 0.97;
  unsigned threads_per_design = 1;
  bool figures = true;
  // The `tradeoff run` options of every design, except the thread count.
  std::vector<std::string> run_arguments() const;
  const Design* find(const std::string& id) const;
};

// Expands the factorial (or the list) and checks every design's scenario with the scenario
// loader. Problems are one InputError naming the sweep file, the line of the value that caused
// them and the designs they affect (the first few of each kind, all kinds).
SweepPlan plan_sweep(const SweepSpec& spec);

// OUT/plan.json and OUT/plan/<id>.yaml, written atomically; read back by `--design` and
// `--collect` (which need no sweep file, only OUT).
inline constexpr const char* kPlanFile = "plan.json";
void write_plan(const SweepPlan& plan, const std::string& out_dir);
SweepPlan read_plan(const std::string& out_dir);
// OUT/plan/<id>.yaml: the design's resolved scenario.
std::string planned_scenario_path(const std::string& out_dir, const Design& d);

}  // namespace tradeoff::sweep
