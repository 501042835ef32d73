#include "solver/pareto_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

#include "abstraction/window_gap.h"
#include "solver/front_membership.h"
#include "solver/robust_values.h"
#include "solver/policy.h"
#include "solver/prediction_error.h"
#include "solver/reference_schedules.h"

namespace tradeoff {
namespace {

using nlohmann::ordered_json;

ReferencePoint reference(const TriangularMdp& mdp, const ParetoFront& front, const std::string& name,
                         std::vector<std::uint8_t> choice, const IntervalMdp* imdp) {
  ReferencePoint r;
  r.name = name;
  const Prediction p = predict(mdp, Policy::deterministic(mdp, choice));
  r.values = p.value;
  r.standard_error = p.se;
  if (imdp) r.robust_bound = robust_bounds(*imdp, Policy::deterministic(mdp, choice));
  r.choice = std::move(choice);
  r.pareto_optimal = is_pareto_optimal(front, r.values);
  r.vertex = vertex_index(front, r.values);
  return r;
}

// The fourth column of the paper's tables.
Objective fourth_column(const ParetoFront& f) {
  return std::find(f.objectives.begin(), f.objectives.end(), Objective::e_duration) != f.objectives.end()
             ? Objective::e_duration
             : Objective::e_energy_loc;
}

std::string saved_percent(double v, double reference) {
  if (!(reference > 0.0)) return "-";
  return fmt::format("{:.1f}", 100.0 * (1.0 - v / reference));
}

// A JSON number that prints as our plain decimal: nlohmann writes doubles with 17 digits,
// which is exact and round-trips; keep that (the CSV carries the plain decimals).
ordered_json values_json(const ObjectiveValues& v) {
  ordered_json j;
  for (Objective o : all_objectives())
    j[objective_name(o)] = std::isfinite(v.get(o)) ? ordered_json(v.get(o)) : ordered_json(nullptr);
  return j;
}

// The standard error and the 95% interval of every objective (null where unknown).
void add_uncertainty(ordered_json& j, const ObjectiveValues& values, const ObjectiveValues& se) {
  ObjectiveValues lo = ObjectiveValues::unknown(), hi = ObjectiveValues::unknown();
  for (Objective o : all_objectives()) {
    const PredictionInterval iv = prediction_interval(o, values.get(o), se.get(o));
    lo.set(o, iv.low);
    hi.set(o, iv.high);
  }
  j["standard_error"] = values_json(se);
  j["ci95_low"] = values_json(lo);
  j["ci95_high"] = values_json(hi);
}

ordered_json schedule_json(const TriangularMdp& mdp, const std::vector<std::uint8_t>& choice) {
  if (!mdp.is_triangular()) {
    ordered_json j = ordered_json::array();
    for (std::uint8_t c : choice) j.push_back(c);
    return j;
  }
  // Row i lists the actions at s_i^0 .. s_i^i; with several modules at s_i^0, then s_i^{j,m}
  // for j = 1..i and every module m (the MDP's state order), as action labels ("on:lidar").
  ordered_json rows = ordered_json::array();
  for (int i = 0; i <= mdp.waypoints(); ++i) {
    ordered_json row = ordered_json::array();
    for (int j = 0; j <= i; ++j)
      for (int m = 0; m < (j == 0 ? 1 : mdp.modules()); ++m) {
        const StateId s = mdp.decision_state(i, j, m);
        row.push_back(mdp.action_label(mdp.state(s).choices[choice[s]]));
      }
    rows.push_back(std::move(row));
  }
  return rows;
}

ordered_json reference_json(const TriangularMdp& mdp, const ReferencePoint& r, bool mdp_is_bounded) {
  ordered_json j;
  j["values"] = values_json(r.values);
  add_uncertainty(j, r.values, r.standard_error);
  j["robust_bound"] = values_json(r.robust_bound);
  if (mdp_is_bounded) j["gap"] = r.gap;
  j["pareto_optimal"] = r.pareto_optimal;
  j["vertex"] = r.vertex >= 0 ? ordered_json(r.vertex + 1) : ordered_json(nullptr);
  j["schedule"] = schedule_json(mdp, r.choice);
  return j;
}

}  // namespace

ParetoReport make_pareto_report(const TriangularMdp& mdp, ParetoFront front, double beta, const IntervalMdp* given) {
  ParetoReport r;
  r.scenario_name = mdp.provenance().scenario_name;
  r.scenario_hash = mdp.provenance().scenario_hash;
  std::optional<IntervalMdp> built;
  if (!given) built = interval_mdp_if_possible(mdp, beta);
  const IntervalMdp* im = given ? given : (built ? &*built : nullptr);
  if (im) {
    RobustSummary rs;
    rs.beta = im->beta();
    rs.statements = im->statements();
    for (Objective o : all_objectives()) rs.optimum.set(o, robust_optimum(*im, o).value);
    r.robust = rs;
  }
  if (mdp.is_triangular()) {
    r.sigma_on = reference(mdp, front, sigma_on_name(mdp, 0), sigma_on_choices(mdp, 0), im);
    for (int m = 1; m < mdp.modules(); ++m)
      r.more_sigma_on.push_back(reference(mdp, front, sigma_on_name(mdp, m), sigma_on_choices(mdp, m), im));
    r.sigma_off = reference(mdp, front, "sigma_off", sigma_off_choices(mdp), im);
  }
  r.front = std::move(front);
  for (ParetoVertex& v : r.front.vertices) {
    const Policy p = Policy::deterministic(mdp, v.choice);
    v.standard_error = prediction_standard_errors(mdp, p);
    if (im) v.robust_bound = robust_bounds(*im, p);
  }
  if (is_bounded(mdp)) {
    WindowSummary w;
    w.window = mdp.provenance().window;
    w.epsilon = mdp.provenance().window_epsilon;
    w.built_states = built_state_count(mdp) - 3;
    w.decision_states = mdp.state_count() - 3;
    w.pruned_choices = pruned_choice_count(mdp);
    w.worst_gap = worst_case_pruned_mass(mdp);
    r.window = w;
    for (ParetoVertex& v : r.front.vertices) v.gap = pruned_mass(mdp, v.choice);
    for (auto* ref : {&r.sigma_on, &r.sigma_off})
      if (*ref) (*ref)->gap = pruned_mass(mdp, (*ref)->choice);
    for (ReferencePoint& ref : r.more_sigma_on) ref.gap = pruned_mass(mdp, ref.choice);
  }
  return r;
}

std::vector<const ReferencePoint*> all_sigma_on(const ParetoReport& report) {
  std::vector<const ReferencePoint*> out;
  if (report.sigma_on) out.push_back(&*report.sigma_on);
  for (const ReferencePoint& r : report.more_sigma_on) out.push_back(&r);
  return out;
}

std::string plain_decimal(double v, int significant) {
  if (v == 0.0 || !std::isfinite(v)) return v == 0.0 ? "0" : fmt::format("{}", v);
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  const int decimals = std::max(0, significant - 1 - e);
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string plain_decimal_or_empty(double v) { return std::isfinite(v) ? plain_decimal(v) : std::string(); }

std::string pareto_table(const ParetoReport& report, double min_p_targ) {
  const ParetoFront& f = report.front;
  const Objective fourth = fourth_column(f);
  const std::string fourth_head = fourth == Objective::e_duration ? "E_duration[s]" : "E_energy_loc[J]";
  std::string out;
  const std::vector<const ReferencePoint*> ons = all_sigma_on(report);
  std::size_t name_width = 12;  // "sigma_on:NAME" may be wider
  for (const ReferencePoint* r : ons) name_width = std::max(name_width, r->name.size());
  // "+-" columns: the prediction's standard error (docs/uncertainty.md), "-" where unknown.
  out += fmt::format("{:<{}} {:>10} {:>9} {:>10} {:>9} {:>14} {:>9} {:>16} {:>9} {:>9}  {}\n", "schedule", name_width, "P_targ",
                     "+-", "P_coll", "+-", "E_energy[J]", "+-", fourth_head, "saved_E%", "saved_4%", "note");
  const ObjectiveValues* on = report.sigma_on ? &report.sigma_on->values : nullptr;
  auto pm = [](double se, int decimals) { return std::isfinite(se) ? fmt::format("{:.{}f}", se, decimals) : "-"; };
  auto row = [&](const std::string& name, const ObjectiveValues& v, const ObjectiveValues& se,
                 const std::string& note) {
    out += fmt::format("{:<{}} {:>10.6f} {:>9} {:>10.6f} {:>9} {:>14.3f} {:>9} {:>16.3f} {:>9} {:>9}  {}\n", name,
                       name_width, v.p_targ, pm(se.p_targ, 6), v.p_coll, pm(se.p_coll, 6), v.energy_j, pm(se.energy_j, 3),
                       v.get(fourth), on ? saved_percent(v.energy_j, on->energy_j) : "-",
                       on ? saved_percent(v.get(fourth), on->get(fourth)) : "-", note);
  };
  for (const ReferencePoint* on_ref : ons) {
    const ReferencePoint& r = *on_ref;
    row(r.name, r.values, r.standard_error,
        r.vertex >= 0 ? fmt::format("vertex {}", r.vertex + 1)
                      : (r.pareto_optimal ? "Pareto optimal, not a vertex" : "dominated"));
  }
  std::size_t shown = 0;
  for (std::size_t v = 0; v < f.vertices.size(); ++v) {
    if (f.vertices[v].values.p_targ < min_p_targ) continue;
    ++shown;
    std::string note;
    if (report.sigma_off && report.sigma_off->vertex == static_cast<int>(v)) note += "sigma_off ";
    for (const ReferencePoint* r : ons)
      if (r->vertex == static_cast<int>(v)) note += r->name + " ";
    row(fmt::format("vertex {}", v + 1), f.vertices[v].values, f.vertices[v].standard_error, note);
  }
  out += fmt::format("{} Pareto vertices", f.vertices.size());
  if (shown != f.vertices.size()) out += fmt::format(" ({} shown, with P_targ >= {})", shown, min_p_targ);
  out += fmt::format("; objectives");
  for (Objective o : f.objectives) out += std::string(" ") + objective_name(o);
  out += "\n";
  auto status = [](const ReferencePoint& r) {
    if (r.vertex >= 0) return fmt::format("Pareto optimal (vertex {})", r.vertex + 1);
    return std::string(r.pareto_optimal ? "Pareto optimal, not a vertex" : "dominated");
  };
  if (report.sigma_on && report.sigma_off) {
    for (const ReferencePoint* r : ons) out += fmt::format("{}: {}; ", r->name, status(*r));
    out += fmt::format("sigma_off: {}\n", status(*report.sigma_off));
  }
  if (!report.more_sigma_on.empty())
    out += fmt::format("saved_E% and saved_4% are relative to {}, the first module's sigma_on\n",
                       report.sigma_on->name);
  if (const auto& w = report.window) {
    double most = 0.0;
    for (const ParetoVertex& v : f.vertices) most = std::max(most, v.gap);
    out += fmt::format("bounded window {}: {} of {} states built; gap at most {} over these vertices, {} under any "
                       "schedule (P_targ and P_coll are bounds within it)\n",
                       window_label(w->window, w->epsilon),
                       w->built_states, w->decision_states, plain_decimal(most, 3), plain_decimal(w->worst_gap, 3));
  }
  if (!f.stats.complete) out += "warning: the vertex cap stopped the refinement; the front is incomplete\n";
  return out;
}

void write_pareto_csv(const ParetoReport& report, std::ostream& out) {
  const ParetoFront& f = report.front;
  // The values first (columns 2.. as before), then per objective its standard error and 95%
  // interval; an unknown one is an empty field.
  // A front without error bars (an MDP read from explicit files) keeps the value columns only.
  bool with_errors = false;
  for (const ParetoVertex& pv : f.vertices)
    for (Objective o : f.objectives) with_errors = with_errors || std::isfinite(pv.standard_error.get(o));
  out << "vertex";
  for (Objective o : f.objectives) out << ',' << objective_name(o);
  if (with_errors)
    for (Objective o : f.objectives)
      out << ',' << objective_name(o) << "_se," << objective_name(o) << "_ci95_low," << objective_name(o)
          << "_ci95_high";
  if (report.window) out << ",gap";
  out << '\n';
  for (std::size_t v = 0; v < f.vertices.size(); ++v) {
    const ParetoVertex& pv = f.vertices[v];
    out << v + 1;
    for (Objective o : f.objectives) out << ',' << plain_decimal(pv.values.get(o));
    for (Objective o : f.objectives) {
      if (!with_errors) break;
      const PredictionInterval iv = prediction_interval(o, pv.values.get(o), pv.standard_error.get(o));
      out << ',' << plain_decimal_or_empty(pv.standard_error.get(o)) << ',' << plain_decimal_or_empty(iv.low) << ','
          << plain_decimal_or_empty(iv.high);
    }
    if (report.window) out << ',' << plain_decimal(pv.gap);
    out << '\n';
  }
}

void write_pareto_json(const ParetoReport& report, const TriangularMdp& mdp, std::ostream& out) {
  const ParetoFront& f = report.front;
  ordered_json root;
  root["format"] = "tradeoff-pareto";
  root["version"] = 2;
  root["solver"] = "embedded";
  root["confidence"] = 0.95;
  root["tool_version"] = TRADEOFF_VERSION;
  root["scenario_name"] = report.scenario_name;
  root["scenario_hash"] = report.scenario_hash;
  ordered_json objectives = ordered_json::array();
  for (Objective o : f.objectives) objectives.push_back(objective_name(o));
  root["objectives"] = objectives;
  root["tolerance"] = f.tolerance;
  root["complete"] = f.stats.complete;
  root["affine_dimension"] = f.affine_dimension;
  root["normalization"] = {{"cost_lo", f.cost_lo}, {"cost_range", f.cost_range}};
  root["oracle_calls"] = f.stats.oracle_calls;
  root["hull_rounds"] = f.stats.hull_rounds;
  if (report.robust)
    root["robust"] = {{"beta", report.robust->beta},
                      {"statements", report.robust->statements},
                      {"optimum", values_json(report.robust->optimum)}};
  else
    root["robust"] = nullptr;
  if (const auto& w = report.window)
    root["window"] = {{"window", w->window},
                      {"epsilon", w->epsilon},
                      {"decision_states", w->decision_states},
                      {"built_states", w->built_states},
                      {"pruned_choices", w->pruned_choices},
                      {"worst_gap", w->worst_gap}};
  ordered_json vertices = ordered_json::array();
  const Objective fourth = fourth_column(f);
  for (std::size_t v = 0; v < f.vertices.size(); ++v) {
    ordered_json j;
    j["vertex"] = v + 1;
    j["values"] = values_json(f.vertices[v].values);
    add_uncertainty(j, f.vertices[v].values, f.vertices[v].standard_error);
    j["robust_bound"] = values_json(f.vertices[v].robust_bound);
    if (report.window) j["gap"] = f.vertices[v].gap;
    if (report.sigma_on && report.sigma_on->values.energy_j > 0.0) {
      const ObjectiveValues& on = report.sigma_on->values;
      j["saved_percent_vs_sigma_on"] = {
          {"E_energy", 100.0 * (1.0 - f.vertices[v].values.energy_j / on.energy_j)},
          {objective_name(fourth),
           on.get(fourth) > 0.0 ? ordered_json(100.0 * (1.0 - f.vertices[v].values.get(fourth) / on.get(fourth)))
                                : ordered_json(nullptr)}};
    }
    j["is_sigma_off"] = report.sigma_off && report.sigma_off->vertex == static_cast<int>(v);
    j["is_sigma_on"] = report.sigma_on && report.sigma_on->vertex == static_cast<int>(v);
    if (!report.more_sigma_on.empty()) {  // which modules' sigma_on this vertex is
      ordered_json of = ordered_json::array();
      for (int m = 0; m < mdp.modules(); ++m)
        if (all_sigma_on(report)[static_cast<std::size_t>(m)]->vertex == static_cast<int>(v))
          of.push_back(mdp.module_names()[static_cast<std::size_t>(m)]);
      j["sigma_on_of"] = std::move(of);
    }
    j["schedule"] = schedule_json(mdp, f.vertices[v].choice);
    vertices.push_back(std::move(j));
  }
  root["vertices"] = std::move(vertices);
  const bool bounded = report.window.has_value();
  root["sigma_on"] = report.sigma_on ? reference_json(mdp, *report.sigma_on, bounded) : ordered_json(nullptr);
  root["sigma_off"] = report.sigma_off ? reference_json(mdp, *report.sigma_off, bounded) : ordered_json(nullptr);
  if (!report.more_sigma_on.empty()) {
    // Every module's sigma_on; "sigma_on" above is the first module's, the percentages' reference.
    ordered_json by_module = ordered_json::array();
    const std::vector<const ReferencePoint*> ons = all_sigma_on(report);
    for (std::size_t m = 0; m < ons.size(); ++m) {
      ordered_json j;
      j["module"] = mdp.module_names().at(m);
      j["name"] = ons[m]->name;
      j.update(reference_json(mdp, *ons[m], bounded));
      by_module.push_back(std::move(j));
    }
    root["modules"] = mdp.module_names();
    root["sigma_on_reference"] = report.sigma_on->name;
    root["sigma_on_by_module"] = std::move(by_module);
  }
  out << root.dump(1) << '\n';
}

}  // namespace tradeoff
