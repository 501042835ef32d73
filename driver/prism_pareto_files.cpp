#include "driver/prism_pareto_files.h"

#include <algorithm>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/pareto_report.h"

namespace tradeoff {

void sort_vertices(PrismParetoResult& result) {
  std::stable_sort(result.vertices.begin(), result.vertices.end(),
                   [&](const ObjectiveValues& a, const ObjectiveValues& b) {
                     for (Objective o : result.objectives) {
                       if (a.cost(o) != b.cost(o)) return a.cost(o) < b.cost(o);
                     }
                     return false;
                   });
  std::sort(result.rays.begin(), result.rays.end());
}

void write_prism_pareto_csv(const PrismParetoResult& result, std::ostream& out) {
  out << "vertex";
  for (Objective o : result.objectives) out << ',' << objective_name(o);
  out << '\n';
  for (std::size_t v = 0; v < result.vertices.size(); ++v) {
    out << v + 1;
    for (Objective o : result.objectives) out << ',' << plain_decimal(result.vertices[v].get(o));
    out << '\n';
  }
}

void write_prism_pareto_json(const PrismParetoResult& result, std::ostream& out) {
  using ordered_json = nlohmann::ordered_json;
  ordered_json root;
  root["format"] = "tradeoff-pareto";
  root["version"] = 1;
  root["solver"] = result.solver;
  root["tool_version"] = TRADEOFF_VERSION;
  root["pareto_epsilon"] = result.pareto_epsilon;
  root["property"] = result.property;
  root["printed_decimals"] = 4;
  ordered_json objectives = ordered_json::array();
  for (Objective o : result.objectives) objectives.push_back(objective_name(o));
  root["objectives"] = objectives;
  ordered_json vertices = ordered_json::array();
  for (std::size_t v = 0; v < result.vertices.size(); ++v) {
    ordered_json values;
    for (Objective o : result.objectives) values[objective_name(o)] = result.vertices[v].get(o);
    vertices.push_back({{"vertex", v + 1}, {"values", values}, {"schedule", nullptr}});
  }
  root["vertices"] = vertices;
  root["rays"] = result.rays;
  out << root.dump(1) << '\n';
}

std::string prism_pareto_table(const PrismParetoResult& result) {
  std::string out = fmt::format("Pareto vertices by {} (-paretoepsilon {:g}; 4 printed decimals; "
                                "no schedules: PRISM-games exports none)\n",
                                result.solver, result.pareto_epsilon);
  out += fmt::format("{:<8}", "vertex");
  for (Objective o : result.objectives) out += fmt::format(" {:>14}", objective_name(o));
  out += '\n';
  for (std::size_t v = 0; v < result.vertices.size(); ++v) {
    out += fmt::format("{:<8}", v + 1);
    for (Objective o : result.objectives) {
      const bool probability = o == Objective::p_targ || o == Objective::p_coll;
      out += probability ? fmt::format(" {:>14.6f}", result.vertices[v].get(o))
                         : fmt::format(" {:>14.3f}", result.vertices[v].get(o));
    }
    out += '\n';
  }
  return out;
}

}  // namespace tradeoff
