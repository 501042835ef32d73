// The figures of `tradeoff run` and `tradeoff compare`: writes the gnuplot data files (workspace
// geometry, trajectories, collisions, Pareto vertices with their intervals) and runs the scripts
// in scripts/*.gp to make SVG and PNG files. gnuplot is started from an argument vector (no
// shell) in the figures' directory and given relative file names only, so any output path works;
// when it is missing the data files are still written and the figures are reported as skipped,
// never as an error.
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
  bool ran = false;       // false: gnuplot missing (skipped) or could not be started
  bool ok = false;        // exited with status 0, read every data file and wrote every output whole
  std::string message;    // for people, one line: why it failed or was skipped (no paths of ours)
};

// Runs `gnuplot -e "<assignments>" SCRIPT` with `working_dir` as its working directory, output
// (both streams) to `log_path`. `assignments` are gnuplot statements such as "fmt='svg'"; file
// names in them should be relative to `working_dir`, so that no path of the caller's (which may
// hold any character) has to pass through gnuplot's parser. `outputs` (relative to
// `working_dir`) are the files the script must write: the run fails if gnuplot exits non-zero,
// could not open one of its data files (gnuplot only warns), or left an output missing,
// empty or cut short; the outputs of a failed run are removed. The message then quotes gnuplot's
// last line of output.
GnuplotResult run_gnuplot(const std::string& script, const std::vector<std::string>& assignments,
                          const std::string& working_dir, const std::string& log_path,
                          const std::vector<std::string>& outputs = {});

// True if `path` is a whole figure: a PNG from its signature to its IEND chunk, or an SVG
// document ending with </svg>; other names: not empty.
bool figure_file_complete(const std::string& path);

// A gnuplot string literal: single quotes, with embedded single quotes doubled.
std::string gnuplot_quote(const std::string& s);

// OUT/figures/{obstacles,target,waypoints}.dat (closed polygons, blank-line separated; the
// waypoints file starts with x~_0).
void write_workspace_data(const Scenario& sc, const std::string& dir);

// front.dat (vertex P_targ P_coll E_energy E_energy_loc E_duration, then per objective in that
// order the 95% interval of its prediction, low and high; NaN where the standard error is unknown)
// and front_references.dat (sigma_on, then sigma_off, same columns; a row of NaN when one is
// missing). The interval of the objective in column c (2..6) is in columns 2c+3 and 2c+4.
void write_front_data(const ParetoReport& report, const std::string& dir, const std::string& stem = "front");

// gnuplot column numbers (in front.dat) and names of the front's objectives: "2 3 4".
std::string front_columns(const std::vector<Objective>& objectives);
std::string front_names(const std::vector<Objective>& objectives);

}  // namespace tradeoff

namespace tradeoff {

struct ValidationResult;

struct FigureSet {
  std::vector<std::string> files;    // figures written, relative to OUT (e.g. figures/workspace_sigma_on.svg)
  std::vector<std::string> missing;  // figures gnuplot failed to make, relative to OUT
  std::vector<std::string> notes;    // skipped (no gnuplot), for the user
  std::vector<std::string> warnings;  // gnuplot ran and failed: a figure report.md cannot show
};

// The data files of run's figures in `dir` (OUT/figures): the workspace geometry, the front and
// per validated schedule collisions_<name>.dat (where its recorded runs collided).
void write_run_figure_data(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& dir);

// Every figure of `tradeoff run`: one workspace figure per validated schedule (its recorded
// runs, from OUT/trajectories/<name>.dat, and where they collided), the Pareto front in 3-D and
// its projections with the vertices' 95% intervals. Data files go to OUT/figures/, gnuplot's log
// to OUT/figures/gnuplot.log. `out_dir` is where the files are written (a staging folder);
// `shown_out_dir`, if not empty, the directory the notes name instead (OUT once moved in).
FigureSet make_run_figures(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& out_dir,
                           const std::string& shown_out_dir = "");

}  // namespace tradeoff
