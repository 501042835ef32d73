#include "sweep/sweep_summary.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <ostream>

#include "common/one_line_text.h"

namespace tradeoff::sweep {
namespace {

using nlohmann::ordered_json;

// Exact LP answers of two designs differ by GLPK's rounding at most: equal within this.
bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)}); }
bool no_worse(double a, double b, bool maximize) {
  if (std::isnan(b)) return true;
  if (std::isnan(a)) return false;
  return close(a, b) || (maximize ? a > b : a < b);
}
bool better(double a, double b, bool maximize) {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  return !close(a, b) && (maximize ? a > b : a < b);
}

// Shortest round-trip text of a value (CSV and Markdown); empty for NaN.
std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
ordered_json json_number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }
ordered_json values_json(const std::optional<ObjectiveValues>& v) {
  if (!v) return nullptr;
  ordered_json j;
  for (Objective o : all_objectives()) j[objective_name(o)] = json_number(v->get(o));
  return j;
}

std::string fidelity_text(const DesignResult& r) {
  if (r.fidelity_values == 0) return "not validated";
  return r.fidelity_inconsistent == 0 ? fmt::format("consistent ({} values)", r.fidelity_values)
                                      : fmt::format("{} of {} inconsistent", r.fidelity_inconsistent, r.fidelity_values);
}

}  // namespace

std::string parameters_text(const SweepPlan& plan, const Design& d) {
  std::string s;
  for (std::size_t p = 0; p < plan.parameter_names.size(); ++p)
    s += (s.empty() ? "" : ", ") + plan.parameter_names[p] + " = " + d.parameters[p];
  return s;
}

const char* design_status_name(DesignStatus s) {
  switch (s) {
    case DesignStatus::done: return "done";
    case DesignStatus::failed: return "failed";
    case DesignStatus::not_run: return "not run";
  }
  return "?";
}

bool dominates_under_requirements(const DesignResult& a, const DesignResult& b) {
  if (!a.answers.feasible) return false;
  if (!b.answers.feasible) return true;
  const RequirementAnswers &x = a.answers, &y = b.answers;
  const bool all_no_worse = no_worse(x.cheapest.energy_j, y.cheapest.energy_j, false) &&
                            no_worse(x.p_targ_max, y.p_targ_max, true) && no_worse(x.p_coll_min, y.p_coll_min, false);
  const bool one_better = better(x.cheapest.energy_j, y.cheapest.energy_j, false) ||
                          better(x.p_targ_max, y.p_targ_max, true) || better(x.p_coll_min, y.p_coll_min, false);
  return all_no_worse && one_better;
}

std::size_t SweepSummary::done() const {
  return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.status == DesignStatus::done; }));
}
std::size_t SweepSummary::failed() const {
  return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.status == DesignStatus::failed; }));
}

SweepSummary summarize_sweep(const SweepPlan& plan, std::vector<SweepRow> rows) {
  SweepSummary s;
  s.plan = &plan;
  s.rows = std::move(rows);
  s.dominated_by.assign(s.rows.size(), {});
  for (std::size_t a = 0; a < s.rows.size(); ++a) {
    if (!s.rows[a].result || !s.rows[a].result->answers.feasible) continue;
    for (std::size_t b = 0; b < s.rows.size(); ++b)
      if (a != b && s.rows[b].result && dominates_under_requirements(*s.rows[a].result, *s.rows[b].result))
        s.dominated_by[b].push_back(a);
  }
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (s.rows[i].result && s.rows[i].result->answers.feasible) s.ranking.push_back(i);
  std::stable_sort(s.ranking.begin(), s.ranking.end(), [&](std::size_t a, std::size_t b) {
    return s.rows[a].result->answers.cheapest.energy_j < s.rows[b].result->answers.cheapest.energy_j;
  });
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const auto& r = s.rows[i].result;
    if (!r || !r->answers.feasible || !r->sigma_on || !(r->sigma_on->energy_j > 0)) continue;
    if (!s.reference || r->sigma_on->energy_j < s.rows[*s.reference].result->sigma_on->energy_j) s.reference = i;
  }
  return s;
}

void write_sweep_csv(const SweepSummary& s, std::ostream& out) {
  const SweepPlan& plan = *s.plan;
  out << "design";
  for (const std::string& p : plan.parameter_names) out << ',' << csv_field(p);
  out << ",status,meets_requirements,min_E_energy,P_targ,P_coll,E_duration,P_targ_max,P_coll_min,"
         "sigma_on_E_energy,sigma_on_P_targ,sigma_on_P_coll,sigma_off_E_energy,sigma_off_P_targ,sigma_off_P_coll,"
         "vertices,fidelity_values,fidelity_inconsistent,dominated_by\n";
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const SweepRow& row = s.rows[i];
    out << row.design->id;
    for (const std::string& v : row.design->parameters) out << ',' << csv_field(v);
    out << ',' << csv_field(design_status_name(row.status));
    if (!row.result) {
      out << std::string(17, ',') << '\n';
      continue;
    }
    const DesignResult& r = *row.result;
    const ObjectiveValues& c = r.answers.cheapest;
    out << ',' << (r.answers.feasible ? "yes" : "no") << ',' << num(c.energy_j) << ',' << num(c.p_targ) << ','
        << num(c.p_coll) << ',' << num(c.duration_s) << ',' << num(r.answers.p_targ_max) << ','
        << num(r.answers.p_coll_min);
    for (const auto& ref : {r.sigma_on, r.sigma_off}) {
      if (ref) out << ',' << num(ref->energy_j) << ',' << num(ref->p_targ) << ',' << num(ref->p_coll);
      else out << ",,,";
    }
    std::string dominated;
    for (std::size_t a : s.dominated_by[i]) dominated += (dominated.empty() ? "" : " ") + s.rows[a].design->id;
    out << ',' << r.vertices << ',' << r.fidelity_values << ',' << r.fidelity_inconsistent << ',' << dominated << '\n';
  }
}

void write_sweep_json(const SweepSummary& s, std::ostream& out) {
  const SweepPlan& plan = *s.plan;
  ordered_json j;
  j["format"] = "tradeoff-sweep";
  j["version"] = 1;
  j["name"] = plan.name;
  j["base"] = plan.base_path;
  j["requirements"] = plan.requirements_text;
  j["runs"] = plan.runs;
  j["parameters"] = plan.parameter_names;
  j["designs_planned"] = s.rows.size();
  j["designs_done"] = s.done();
  j["designs_failed"] = s.failed();
  auto& designs = j["designs"] = ordered_json::array();
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const SweepRow& row = s.rows[i];
    ordered_json d;
    d["id"] = row.design->id;
    ordered_json params;
    for (std::size_t p = 0; p < plan.parameter_names.size(); ++p) params[plan.parameter_names[p]] = row.design->parameters[p];
    d["parameters"] = std::move(params);
    d["status"] = design_status_name(row.status);
    if (row.status == DesignStatus::failed) {
      d["failure"] = row.failure;
      d["log"] = row.log;
    }
    if (row.result) {
      const DesignResult& r = *row.result;
      d["meets_requirements"] = r.answers.feasible;
      d["cheapest"] = values_json(r.answers.feasible ? std::optional<ObjectiveValues>(r.answers.cheapest) : std::nullopt);
      d["P_targ_max"] = json_number(r.answers.p_targ_max);
      d["P_coll_min"] = json_number(r.answers.p_coll_min);
      d["sigma_on"] = values_json(r.sigma_on);
      d["sigma_off"] = values_json(r.sigma_off);
      d["vertices"] = r.vertices;
      d["fidelity"] = {{"values", r.fidelity_values}, {"inconsistent", r.fidelity_inconsistent}};
      ordered_json by = ordered_json::array();
      for (std::size_t a : s.dominated_by[i]) by.push_back(s.rows[a].design->id);
      d["dominated_by"] = std::move(by);
    }
    designs.push_back(std::move(d));
  }
  ordered_json ranking = ordered_json::array();
  for (std::size_t i : s.ranking) ranking.push_back(s.rows[i].design->id);
  j["ranking"] = std::move(ranking);
  out << j.dump(1) << '\n';
}

std::string sweep_markdown(const SweepSummary& s, const std::vector<std::string>& figures) {
  const SweepPlan& plan = *s.plan;
  std::string md = fmt::format("# Sweep {}\n\n", one_line_text(plan.name));
  md += fmt::format("Base scenario `{}`; {} designs over {}. Requirements: {}. Each design: `tradeoff run` with {} "
                    "closed-loop runs per schedule.\n\n",
                    one_line_text(plan.base_path), s.rows.size(),
                    plan.parameter_names.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(plan.parameter_names, ", ")),
                    plan.requirements_text.empty() ? "none" : plan.requirements_text, plan.runs);
  md += fmt::format("{} done, {} failed, {} not run; {} meet the requirements.\n\n", s.done(), s.failed(),
                    s.rows.size() - s.done() - s.failed(), s.ranking.size());
  // Each design's saving against its own sigma_on says what scheduling gains on that hardware;
  // against one common sigma_on, what the design gains over the best always-on design.
  const std::optional<ObjectiveValues> reference_on =
      s.reference ? s.rows[*s.reference].result->sigma_on : std::nullopt;
  const std::string reference_label =
      s.reference ? "saving vs " + s.rows[*s.reference].design->id + "'s sigma_on" : std::string("saving vs common sigma_on");
  auto saving_text = [](const std::optional<ObjectiveValues>& on, double energy_j) {
    if (!on || !(on->energy_j > 0)) return std::string("-");
    return fmt::format("{:.1f}%", 100.0 * (on->energy_j - energy_j) / on->energy_j);
  };
  auto header = [&] {
    std::string h = "| rank | design |";
    std::string sep = "|---:|---|";
    for (const std::string& p : plan.parameter_names) {
      h += " " + p + " |";
      sep += "---|";
    }
    h += " min E_energy (J) | P_targ | P_coll | E_duration (s) | max P_targ | min P_coll | saving vs own sigma_on | " +
         reference_label + " | fidelity | dominated by |\n";
    sep += "---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
    return h + sep;
  };
  auto row_text = [&](std::size_t rank, std::size_t i) {
    const SweepRow& row = s.rows[i];
    const DesignResult& r = *row.result;
    std::string line = fmt::format("| {} | {} |", rank, row.design->id);
    for (const std::string& v : row.design->parameters) line += " " + one_line_text(v) + " |";
    const ObjectiveValues& c = r.answers.cheapest;
    const std::string saving = saving_text(r.sigma_on, c.energy_j) + " | " + saving_text(reference_on, c.energy_j);
    std::string dominated;
    for (std::size_t k = 0; k < s.dominated_by[i].size() && k < 6; ++k)
      dominated += (k ? ", " : "") + s.rows[s.dominated_by[i][k]].design->id;
    if (s.dominated_by[i].size() > 6) dominated += fmt::format(" (+{})", s.dominated_by[i].size() - 6);
    line += fmt::format(" {:.1f} | {:.4f} | {:.4f} | {:.1f} | {:.4f} | {:.4f} | {} | {} | {} |\n", c.energy_j, c.p_targ,
                        c.p_coll, c.duration_s, r.answers.p_targ_max, r.answers.p_coll_min, saving, fidelity_text(r),
                        dominated.empty() ? "none" : dominated);
    return line;
  };
  if (!s.ranking.empty()) {
    const SweepRow& best = s.rows[s.ranking.front()];
    md += fmt::format("**Best design: {}** ({}): minimum expected energy {:.1f} J meeting the requirements.\n\n",
                      best.design->id, one_line_text(parameters_text(plan, *best.design)),
                      best.result->answers.cheapest.energy_j);
    if (reference_on)
      md += fmt::format("Savings: \"saving vs own sigma_on\" compares each design's min E_energy with the always-on "
                        "schedule sigma_on of the same design (what scheduling gains on that hardware); \"{}\" with "
                        "one common reference for every row, the sigma_on of {} ({:.1f} J), the least sigma_on energy "
                        "among the designs meeting the requirements.\n\n",
                        reference_label, s.rows[*s.reference].design->id, reference_on->energy_j);
    std::vector<std::size_t> undominated;
    for (std::size_t i : s.ranking)
      if (s.dominated_by[i].empty()) undominated.push_back(i);
    md += fmt::format("## Designs no other design dominates under the requirements ({})\n\n", undominated.size());
    md += "A design dominates another when it meets the requirements and is at least as good in minimum energy, "
          "maximum P_targ and minimum P_coll under them, and better in one (exact LPs on each design's MDP).\n\n";
    md += header();
    std::size_t rank = 0;
    for (std::size_t i : s.ranking) {
      ++rank;
      if (s.dominated_by[i].empty()) md += row_text(rank, i);
    }
    md += "\n## Every design meeting the requirements, cheapest first\n\n";
    md += header();
    rank = 0;
    for (std::size_t i : s.ranking) {
      if (++rank > 50) {
        md += fmt::format("\n({} more in sweep.csv)\n", s.ranking.size() - 50);
        break;
      }
      md += row_text(rank, i);
    }
    md += "\n";
  } else {
    md += "**No finished design meets the requirements.**\n\n";
  }
  std::vector<std::size_t> unmet;
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (s.rows[i].result && !s.rows[i].result->answers.feasible) unmet.push_back(i);
  if (!unmet.empty()) {
    md += fmt::format("## Designs that cannot meet the requirements ({})\n\n", unmet.size());
    md += "| design | parameters | max P_targ | min P_coll |\n|---|---|---:|---:|\n";
    for (std::size_t i : unmet) {
      const DesignResult& r = *s.rows[i].result;
      md += fmt::format("| {} | {} | {} | {} |\n", s.rows[i].design->id, one_line_text(parameters_text(plan, *s.rows[i].design)),
                        std::isfinite(r.answers.p_targ_max) ? fmt::format("{:.4f}", r.answers.p_targ_max) : "-",
                        std::isfinite(r.answers.p_coll_min) ? fmt::format("{:.4f}", r.answers.p_coll_min) : "-");
    }
    md += "\n";
  }
  if (s.failed() + (s.rows.size() - s.done() - s.failed()) > 0) {
    md += "## Designs without results\n\n| design | status | what happened | log |\n|---|---|---|---|\n";
    for (const SweepRow& row : s.rows)
      if (row.status != DesignStatus::done)
        md += fmt::format("| {} | {} | {} | {} |\n", row.design->id, design_status_name(row.status),
                          one_line_text(row.failure.empty() ? "-" : row.failure), row.log.empty() ? "-" : row.log);
    md += "\n";
  }
  if (!figures.empty()) {
    md += "## Figures\n\n";
    for (const std::string& f : figures) md += fmt::format("![{}]({})\n\n", f, f);
  }
  md += "Each design's own report: `designs/<id>/report.md`. Every value: `sweep.csv`, `sweep.json`.\n";
  return md;
}

}  // namespace tradeoff::sweep
