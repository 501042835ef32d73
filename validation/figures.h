// The figures of `tradeoff run` and `tradeoff compare`: writes the gnuplot data files (workspace
// geometry, trajectories, Pareto vertices) and runs the scripts in scripts/*.gp to make SVG and
// PNG files. gnuplot is started from an argument vector (no shell); when it is missing the data
// files are still written and the figures are reported as skipped, never as an error.
#pragma once

#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "solver/objective.h"
#include "solver/pareto_report.h"

namespace tradeoff {

// The directory of the gnuplot scripts: $TRADEOFF_SCRIPTS_DIR, else the source tree's scripts/.
std::string gnuplot_scripts_dir();
// True if `gnuplot` can be started (found in PATH).
bool gnuplot_available();

struct GnuplotResult {
  bool ran = false;       // false: gnuplot missing (skipped)
  bool ok = false;        // exited with status 0
  std::string message;    // for people: why it failed or was skipped
};

// Runs `gnuplot -e "<assignments>" SCRIPT` in `working_dir`, output (both streams) to `log_path`.
// `assignments` are gnuplot statements such as "fmt='svg'".
GnuplotResult run_gnuplot(const std::string& script, const std::vector<std::string>& assignments,
                          const std::string& working_dir, const std::string& log_path);

// A gnuplot string literal: single quotes, with embedded single quotes doubled.
std::string gnuplot_quote(const std::string& s);

// OUT/figures/{obstacles,target,waypoints}.dat (closed polygons, blank-line separated; the
// waypoints file starts with x~_0).
void write_workspace_data(const Scenario& sc, const std::string& dir);

// front.dat (vertex P_targ P_coll E_energy E_energy_loc E_duration) and references.dat
// (sigma_on, then sigma_off, same columns; a row of NaN when one is missing).
void write_front_data(const ParetoReport& report, const std::string& dir, const std::string& stem = "front");

// gnuplot column numbers (in front.dat) and names of the front's objectives: "2 3 4".
std::string front_columns(const std::vector<Objective>& objectives);
std::string front_names(const std::vector<Objective>& objectives);

}  // namespace tradeoff

namespace tradeoff {

struct ValidationResult;

struct FigureSet {
  std::vector<std::string> files;  // figures written, relative to OUT (e.g. figures/workspace_sigma_on.svg)
  std::vector<std::string> notes;  // skipped / failed, for the user
};

// Every figure of `tradeoff run`: one workspace figure per validated schedule (its recorded
// runs, from OUT/trajectories/<name>.dat), the Pareto front in 3-D and its projections. Data
// files go to OUT/figures/, gnuplot's log to OUT/figures/gnuplot.log.
FigureSet make_run_figures(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& out_dir);

}  // namespace tradeoff
