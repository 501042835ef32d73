// What `tradeoff pareto` reports about a front: the vertices plus the paper's reference
// schedules sigma_on / sigma_off (their values, whether they are Pareto optimal, which vertex
// they are; one sigma_on per localization module when there are several), and the writers of the paper-style table, OUT/pareto.csv and OUT/pareto.json
// (formats in docs/solver.md). Deterministic output: fixed order, fixed precision, no times.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/interval_mdp.h"
#include "abstraction/triangular_mdp.h"
#include "solver/pareto_front.h"

namespace tradeoff {

struct ReferencePoint {
  std::string name;  // "sigma_on", "sigma_off", "sigma_on:NAME" (several modules)
  ObjectiveValues values;
  ObjectiveValues standard_error = ObjectiveValues::unknown();  // solver/prediction_error.h
  ObjectiveValues robust_bound = ObjectiveValues::unknown();    // solver/interval_mdp.h
  std::vector<std::uint8_t> choice;  // per MDP state id
  double gap = 0.0;                  // mass beyond the window (bounded MDPs)
  bool pareto_optimal = false;
  int vertex = -1;  // index into front.vertices, -1 if not a vertex
};

// The robust single-objective optima (Pmaxmin P_targ, Pminmax P_coll, Rminmax of the rewards).
struct RobustSummary {
  double beta = 0.05;
  std::size_t statements = 0;  // intervals and bounds of the union bound
  ObjectiveValues optimum = ObjectiveValues::unknown();
};

inline constexpr double kDefaultRobustBeta = 0.05;

// A bounded abstraction (docs/semantics.md "Bounded window"): which window, how much was built,
// and the most probability any schedule can lose beyond it.
struct WindowSummary {
  std::string window;   // "K" or "auto"
  double epsilon = 0.0; // auto's threshold; 0 otherwise
  std::size_t built_states = 0, decision_states = 0, pruned_choices = 0;
  double worst_gap = 0.0;
};

struct ParetoReport {
  ParetoFront front;
  std::optional<RobustSummary> robust;  // absent when the MDP carries no counts or spread
  // Triangular MDPs only. With two or more modules sigma_on is the first module's
  // ("sigma_on:NAME"), the one the saved percentages are relative to, and more_sigma_on holds
  // the other modules' in module order; with one module more_sigma_on is empty.
  std::optional<ReferencePoint> sigma_on, sigma_off;
  std::vector<ReferencePoint> more_sigma_on;
  std::optional<WindowSummary> window;                // bounded MDPs only
  std::string scenario_name, scenario_hash;
};

// Evaluates sigma_on / sigma_off (for a triangular MDP) and places them against the front, and
// gives every vertex and reference schedule its standard errors.
// `imdp`: the MDP's interval MDP when the caller has built it already (it takes about 8 us per
// choice); otherwise one is built here at `beta` when the MDP has the data.
ParetoReport make_pareto_report(const TriangularMdp& mdp, ParetoFront front, double beta = kDefaultRobustBeta,
                                const IntervalMdp* imdp = nullptr);

// At least 12 significant digits, never an exponent ("0.000123456789012", "6543.21").
std::string plain_decimal(double v, int significant = 12);
// plain_decimal, or "" for a value that is not known (NaN): an empty CSV field.
std::string plain_decimal_or_empty(double v);

// Every sigma_on of the report: sigma_on, then more_sigma_on.
std::vector<const ReferencePoint*> all_sigma_on(const ParetoReport& report);

// The paper's table (Table I): the sigma_on row (one per module, sigma_on:NAME, with several),
// then every vertex (numbered from 1) with P_targ, P_coll, E_energy, E_energy_loc (E_duration
// when it is an objective), and the % of both energies saved over sigma_on (the first module's);
// sigma_on / sigma_off marked where they are vertices.
// Vertices with P_targ below `min_p_targ` are left out of the rows (the count says so).
std::string pareto_table(const ParetoReport& report, double min_p_targ = 0.0);

void write_pareto_csv(const ParetoReport& report, std::ostream& out);
void write_pareto_json(const ParetoReport& report, const TriangularMdp& mdp, std::ostream& out);

}  // namespace tradeoff
