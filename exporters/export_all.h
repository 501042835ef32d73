// One call that writes every requested export of an MDP into an output directory (model.prism,
// model.props, model-games.prism, model-games.props, model.tra/.sta/.lab, model-*.trew,
// model.dot, model-robust.prism/.props, model-sched.prism/.props). Used by `tradeoff export`, and by
// `abstract` / `run`, which write all formats.
#pragma once

#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "abstraction/triangular_mdp.h"
#include "exporters/dot_writer.h"
#include "exporters/fixed_schedule.h"
#include "exporters/prism_props_writer.h"

namespace tradeoff::exporters {

struct ExportFormats {
  bool prism = false;           // model.prism (mdp)
  bool props = false;           // model.props
  bool games = false;           // model-games.prism (smg) + model-games.props
  bool explicit_files = false;  // model.tra, model.sta, model.lab, model-<reward>.trew
  bool dot = false;             // model.dot (small models only)
  // model-robust.prism + model-robust.props (the interval MDP; abstractions with spread only)
  bool robust = false;
  // model-sched.prism + model-sched.props (the DTMC of ExportOptions::schedules; none given: skipped)
  bool sched = false;
  // With `all`, a model too large to draw skips model.dot with a note instead of failing.
  bool dot_only_if_small = false;

  static ExportFormats all();
  // "prism,props,games,explicit,dot,robust,sched" or "all"; throws InputError (field `option`) on unknown names.
  static ExportFormats parse(const std::string& list, const std::string& option = "--format");
};

struct ExportOptions {
  PropertyOptions properties;  // set duration_objective when E_duration is an objective
  DotOptions dot;
  double robust_beta = 0.05;  // confidence 1 - beta of model-robust.prism
  // The schedules model-sched.prism fixes, sched = 1, 2, ... (`export` and `abstract`: sigma_on,
  // sigma_off; `run` rewrites it with its validated schedules and the Pareto vertices).
  std::vector<FixedSchedule> schedules;
};

struct ExportResult {
  std::vector<std::string> files;  // paths written, in writing order
  std::vector<std::string> notes;  // for the user, e.g. why model.dot was skipped
};

// True if the objective names (as in scenarios: E_energy, P_targ, P_coll, E_duration) include
// the duration; "duration" alone is accepted too.
bool has_duration_objective(const std::vector<std::string>& objectives);
// The scenario's objectives include the duration: listed, or by default for linear2d (the
// hardware case; the solver's default objective list does the same).
bool scenario_has_duration_objective(const Scenario& scenario);

// The schedule-fixed DTMC and its properties, atomically: <stem>.prism and <stem>.props in out_dir
// (model-sched for `run`, schedule for `tradeoff schedule`). selectable: as in write_schedule_model.
// Returns the two paths.
std::vector<std::string> write_schedule_files(const TriangularMdp& mdp, const std::vector<FixedSchedule>& schedules,
                                              const std::string& out_dir, const std::string& stem = "model-sched",
                                              bool selectable = true);

// Creates `out_dir` if needed; every file is written atomically.
ExportResult export_all(const TriangularMdp& mdp, const std::string& out_dir,
                        const ExportFormats& formats = ExportFormats::all(),
                        const ExportOptions& options = {});

}  // namespace tradeoff::exporters
