// OUT/report.md of `tradeoff run`: the paper-style tables (Table I: sigma_on row, every Pareto
// vertex, % of total and of localization energy — or duration — saved over sigma_on, sigma_off
// marked; the hardware view of the vertices with P_targ >= 0.95 plus the vertex count), the
// validated schedules and the validation table, and the list of files. Deterministic text.
#pragma once

#include <string>
#include <vector>

#include "abstraction/scenario.h"
#include "abstraction/triangular_mdp.h"
#include "validation/design_points.h"
#include "validation/monte_carlo.h"

namespace tradeoff {

struct RunReportInput {
  const Scenario* scenario = nullptr;
  const TriangularMdp* mdp = nullptr;
  const DesignAnalysis* design = nullptr;
  const std::vector<ValidationResult>* validation = nullptr;
  std::vector<std::string> figures;  // paths relative to OUT
  std::vector<std::string> warnings;  // what the command warned about on stderr, repeated near the top
  std::vector<std::string> missing_figures;  // figures gnuplot failed to make, relative to OUT
  double hardware_min_p_targ = 0.95;
};

std::string run_report_markdown(const RunReportInput& in);

// The fourth column of the paper's tables: E_duration when it is an objective, else E_energy_loc.
Objective fourth_table_column(const std::vector<Objective>& objectives);

// The Pareto table rows (Markdown): sigma_on, then the vertices with P_targ >= min_p_targ.
std::string pareto_markdown_table(const ParetoReport& report, double min_p_targ = -1.0);

}  // namespace tradeoff
