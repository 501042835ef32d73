// The files and tables of the closed-loop validation: OUT/validation.json (per schedule its
// name, `predicted`, `simulated`, `ci95_half_width`, `ci95_low`, `ci95_high` keyed by the
// objective names of pareto.csv, `runs`, the prediction's standard errors, the objectives outside
// the simulation's interval and those inconsistent with both errors, and an overall verdict),
// OUT/validation.csv, the Markdown table of report.md, and the sample-trajectory data files the
// workspace figures plot. Formats in docs/validation.md. Fixed order and precision.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "validation/monte_carlo.h"

namespace tradeoff {

void write_validation_json(const std::vector<ValidationResult>& results, const Scenario& sc, std::ostream& out);
void write_validation_csv(const std::vector<ValidationResult>& results, std::ostream& out);

// One row per schedule and objective: predicted and its standard error, simulated, 95% interval,
// difference, whether the prediction lies inside the interval, and the verdict with both errors
// (ValidationResult::consistent), marked where they disagree.
std::string validation_table(const std::vector<ValidationResult>& results);

// gnuplot data of the recorded runs: "time_s x_m y_m status" (status 0 off, 1 booting, 2 on),
// one block per run separated by two blank lines (gnuplot's `index`), with a comment header.
// With two or more modules (`modules`: their names) module m booting is 1 + 2m and on 2 + 2m.
void write_trajectory_data(const ValidationResult& result, std::ostream& out,
                           const std::vector<std::string>& modules = {});
// gnuplot data of where the recorded runs collided: "x_m y_m run", one row per recorded run that
// ended in a collision (its last point in write_trajectory_data, same precision), in run order.
// Returns the number of rows.
std::size_t write_collision_data(const ValidationResult& result, std::ostream& out);

// Number formatting shared by the tables: probabilities with 4 decimals, energies and
// durations with 1 (as in the paper's tables).
std::string format_objective(Objective o, double v);
// The line a user reads at the end: how many predicted values the closed loop contradicts once
// both sampling errors are counted, beside how many lie outside the simulation's interval alone.
std::string verdict_line(const std::vector<ValidationResult>& results);

// A standard error: 4 decimals for a probability, 2 otherwise; "-" when unknown (NaN).
std::string format_standard_error(Objective o, double se);

}  // namespace tradeoff

namespace tradeoff {

// Writes OUT/validation.json, OUT/validation.csv and OUT/trajectories/<name>.dat (atomically).
// Returns the paths written.
std::vector<std::string> write_validation_outputs(const std::vector<ValidationResult>& results, const Scenario& sc,
                                                  const std::string& out_dir);

}  // namespace tradeoff
