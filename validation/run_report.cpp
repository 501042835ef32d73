#include "validation/run_report.h"

#include <algorithm>
#include <fmt/format.h>

#include "abstraction/window_gap.h"
#include "common/one_line_text.h"
#include "validation/validation_files.h"

namespace tradeoff {
namespace {

std::string saved(double v, double reference) {
  if (!(reference > 0.0)) return "-";
  return fmt::format("{:.1f}", 100.0 * (1.0 - v / reference));
}

std::string bound_cell(Objective o, const ObjectiveValues& b) { return format_objective(o, b.get(o)); }

// "With confidence 1 - beta: P_targ >= ..., P_coll <= ..., E_energy <= ..." per validated schedule
// (and whether the closed loop respected it) and per vertex, and the robust optima.
std::string robust_section(const DesignAnalysis& d, const std::vector<ValidationResult>* validation) {
  const ParetoReport& rep = d.report;
  if (!rep.robust) return "";
  const RobustSummary& rs = *rep.robust;
  std::string s = fmt::format(
      "\n## Robust guarantees (confidence {:.0f}%)\n\n"
      "Every transition probability and reward mean of the MDP bounded from its counts (Clopper-Pearson "
      "intervals, empirical-Bernstein bounds, {} statements under one union bound at beta = {}); the "
      "worst case of each schedule over all MDPs inside the intervals (docs/uncertainty.md). With "
      "{:.0f}% confidence the abstraction's limit (infinitely many particles) does at least this well.\n\n",
      100 * (1 - rs.beta), rs.statements, rs.beta, 100 * (1 - rs.beta));
  s += "| schedule | P_targ >= | P_coll <= | E_energy [J] <= | E_energy_loc [J] <= | E_duration [s] <= | closed loop "
       "respected it |\n|---|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    const DesignPoint& p = d.points[k];
    std::string respected = "-";
    if (validation && k < validation->size()) {
      std::string broken;
      for (Objective o : all_objectives())
        if (!(*validation)[k].robust_respected(o)) broken += (broken.empty() ? "" : ", ") + std::string(objective_name(o));
      respected = broken.empty() ? "yes" : "**NO**: " + broken;
    }
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.name, bound_cell(Objective::p_targ, p.robust_bound),
                     bound_cell(Objective::p_coll, p.robust_bound), bound_cell(Objective::e_energy, p.robust_bound),
                     bound_cell(Objective::e_energy_loc, p.robust_bound),
                     bound_cell(Objective::e_duration, p.robust_bound), respected);
  }
  s += "\nPer Pareto vertex:\n\n| vertex | P_targ >= | P_coll <= | E_energy [J] <= |\n|---|---:|---:|---:|\n";
  for (std::size_t v = 0; v < rep.front.vertices.size(); ++v) {
    const ObjectiveValues& b = rep.front.vertices[v].robust_bound;
    s += fmt::format("| {} | {} | {} | {} |\n", v + 1, bound_cell(Objective::p_targ, b), bound_cell(Objective::p_coll, b),
                     bound_cell(Objective::e_energy, b));
  }
  s += fmt::format(
      "\nRobust optima over all schedules: the highest guaranteed P_targ {} (PRISM's Pmaxmin), the lowest "
      "guaranteed P_coll {} (Pminmax), the lowest guaranteed E_energy {} J (Rminmax).\n",
      format_objective(Objective::p_targ, rs.optimum.p_targ), format_objective(Objective::p_coll, rs.optimum.p_coll),
      format_objective(Objective::e_energy, rs.optimum.energy_j));
  return s;
}

}  // namespace

Objective fourth_table_column(const std::vector<Objective>& objectives) {
  return std::find(objectives.begin(), objectives.end(), Objective::e_duration) != objectives.end()
             ? Objective::e_duration
             : Objective::e_energy_loc;
}

std::string pareto_markdown_table(const ParetoReport& report, double min_p_targ) {
  const Objective fourth = fourth_table_column(report.front.objectives);
  const bool dur = fourth == Objective::e_duration;
  const ObjectiveValues* on = report.sigma_on ? &report.sigma_on->values : nullptr;
  std::string s = fmt::format("| schedule | P_targ | P_coll | E_energy [J] | {} | E_energy saved [%] | {} saved [%] | note |\n"
                              "|---|---:|---:|---:|---:|---:|---:|---|\n",
                              dur ? "E_duration [s]" : "E_energy_loc [J]", dur ? "E_duration" : "E_energy_loc");
  auto cell = [](Objective o, const ObjectiveValues& v, const ObjectiveValues& se) {
    return format_objective(o, v.get(o)) + " ± " + format_standard_error(o, se.get(o));
  };
  auto row = [&](const std::string& name, const ObjectiveValues& v, const ObjectiveValues& se, const std::string& note) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", name, cell(Objective::p_targ, v, se),
                     cell(Objective::p_coll, v, se), cell(Objective::e_energy, v, se), cell(fourth, v, se),
                     on ? saved(v.energy_j, on->energy_j) : "-", on ? saved(v.get(fourth), on->get(fourth)) : "-", note);
  };
  if (report.sigma_on) {
    const ReferencePoint& r = *report.sigma_on;
    row("sigma_on", r.values, r.standard_error,
        r.vertex >= 0 ? fmt::format("vertex {}", r.vertex + 1)
                      : (r.pareto_optimal ? "Pareto optimal, not a vertex" : "dominated"));
  }
  for (std::size_t v = 0; v < report.front.vertices.size(); ++v) {
    const ObjectiveValues& val = report.front.vertices[v].values;
    if (val.p_targ < min_p_targ) continue;
    std::string note;
    if (report.sigma_off && report.sigma_off->vertex == static_cast<int>(v)) note = "**sigma_off**";
    if (report.sigma_on && report.sigma_on->vertex == static_cast<int>(v)) note += (note.empty() ? "" : ", ") + std::string("**sigma_on**");
    row(std::to_string(v + 1), val, report.front.vertices[v].standard_error, note);
  }
  return s;
}

std::string run_report_markdown(const RunReportInput& in) {
  const Scenario& sc = *in.scenario;
  const TriangularMdp& mdp = *in.mdp;
  const DesignAnalysis& d = *in.design;
  const ParetoReport& rep = d.report;
  std::string s;
  const std::string name = one_line_text(sc.name);
  s += fmt::format("# Trade-off analysis: {}\n\n", name);
  // The warnings the command printed, where a reader of the report cannot miss them.
  for (const std::string& w : in.warnings) s += "> **Warning:** " + markdown_text(w) + "\n\n";
  s += fmt::format("- scenario `{}` (model {}, hash {}), {} waypoints\n", name, robot_model_name(sc.model),
                   sc.source_hash, sc.waypoint_count());
  // The linear model's covariance is the same either way, so the setting is named only where it acts.
  const std::string covariance =
      (sc.model == RobotModel::linear2d ? "" : fmt::format(", {} filter covariance", covariance_model_name(sc.covariance))) +
      fmt::format(", {} beliefs", belief_model_name(sc.belief));
  s += fmt::format("- MDP: {} states, {} state-action pairs, {} particles per belief, seed {}{}, {} on-law timeouts\n",
                   mdp.state_count(), mdp.choice_count(), mdp.particles(), mdp.provenance().seed, covariance,
                   mdp.provenance().timeouts);
  std::string objs;
  for (Objective o : rep.front.objectives) objs += (objs.empty() ? "" : ", ") + std::string(objective_name(o));
  s += fmt::format("- objectives: {}; {} Pareto vertices (affine dimension {}{})\n", objs, rep.front.vertices.size(),
                   rep.front.affine_dimension, rep.front.stats.complete ? "" : ", INCOMPLETE: vertex limit reached");
  if (rep.sigma_on)
    s += fmt::format("- sigma_on is {}; sigma_off is {}\n",
                     rep.sigma_on->vertex >= 0 ? fmt::format("vertex {}", rep.sigma_on->vertex + 1)
                                               : (rep.sigma_on->pareto_optimal ? "Pareto optimal" : "dominated"),
                     rep.sigma_off->vertex >= 0 ? fmt::format("vertex {}", rep.sigma_off->vertex + 1)
                                                : (rep.sigma_off->pareto_optimal ? "Pareto optimal" : "dominated"));
  if (const auto& w = rep.window) {
    double most = 0.0;
    for (const ParetoVertex& v : rep.front.vertices) most = std::max(most, v.gap);
    s += fmt::format("- bounded window {}: {} of {} decision states built ({} pruned choices); the gap, the probability "
                     "of reaching a state not built, is at most {} under any schedule and {} over the Pareto vertices. "
                     "P_targ is a lower and P_coll an upper bound on the full MDP's, each within the schedule's gap; "
                     "E_energy and E_duration leave out what the pruned robots would spend after the window "
                     "(docs/semantics.md, Bounded window)\n",
                     window_label(w->window, w->epsilon),
                     w->built_states, w->decision_states, w->pruned_choices, plain_decimal(w->worst_gap, 3),
                     plain_decimal(most, 3));
    s += "- gap of the validated schedules:";
    for (const DesignPoint& p : d.points) s += fmt::format(" {} {};", p.name, plain_decimal(p.gap, 3));
    s.back() = '\n';
  }
  s += "\n## Pareto front (the paper's Table I)\n\n";
  s += "Each row is evaluated exactly on the MDP under that row's schedule; ± is the prediction's standard "
       "error from the particles per belief (docs/uncertainty.md); \"saved\" is 100 x (1 - v / v(sigma_on)).\n\n";
  s += pareto_markdown_table(rep);
  if (fourth_table_column(rep.front.objectives) == Objective::e_duration) {
    std::size_t count = 0;
    for (const ParetoVertex& v : rep.front.vertices) count += v.values.p_targ >= in.hardware_min_p_targ ? 1 : 0;
    s += fmt::format("\n### Vertices with P_targ >= {} ({} of {} vertices)\n\n", in.hardware_min_p_targ, count,
                     rep.front.vertices.size());
    s += pareto_markdown_table(rep, in.hardware_min_p_targ);
  }
  s += "\n## Validated schedules\n\n| schedule | how it was chosen | P_targ | P_coll | E_energy [J] | E_energy_loc [J] | "
       "E_duration [s] |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const DesignPoint& p : d.points) {
    auto cell = [&](Objective o) {
      return format_objective(o, p.values.get(o)) + " ± " + format_standard_error(o, p.standard_error.get(o));
    };
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.name, p.description, cell(Objective::p_targ),
                     cell(Objective::p_coll), cell(Objective::e_energy), cell(Objective::e_energy_loc),
                     cell(Objective::e_duration));
  }
  if (in.validation && !in.validation->empty()) {
    const ValidationResult& first = in.validation->front();
    s += fmt::format("\n## Closed-loop validation ({} runs per schedule, seed {})\n\n", first.runs, first.seed);
    s += "Predicted: the schedule on the MDP, ± its standard error from the particles per belief. "
         "Simulated: independent runs of the continuous closed loop (its own Kalman filter, no "
         "resampling, no belief reset); 95% intervals: Wilson for probabilities, Student-t for means. "
         "\"inside\" says whether the prediction lies in the simulation's interval, which measures only "
         "the runs' sampling error. \"consistent\" counts both errors: |predicted - simulated| <= "
         "1.96 sqrt(se_predicted^2 + se_simulated^2) (docs/uncertainty.md). The optimized schedules are "
         "chosen on the same MDP, which makes their predictions slightly optimistic.\n\n";
    s += validation_table(*in.validation);
    std::size_t timeouts = 0;
    for (const ValidationResult& r : *in.validation) timeouts += r.timeouts;
    s += fmt::format("\n{}; {} on-law timeout(s) in the runs.\n", verdict_line(*in.validation), timeouts);
  }
  s += robust_section(d, in.validation);
  if (!in.figures.empty() || !in.missing_figures.empty()) {
    s += "\n## Figures\n\n";
    for (const std::string& f : in.figures) s += fmt::format("- [{}]({})\n", f, f);
    // Named, not linked: gnuplot's reason is in figures/gnuplot.log and was printed on stderr.
    for (const std::string& f : in.missing_figures)
      s += fmt::format("- {} was not made: gnuplot failed (figures/gnuplot.log)\n", f);
  }
  s += "\n## Files\n\nSee docs/outputs.md for every file in this directory.\n";
  return s;
}

}  // namespace tradeoff
