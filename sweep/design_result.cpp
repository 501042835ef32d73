#include "sweep/design_result.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "abstraction/mdp_json.h"
#include "common/atomic_file.h"
#include "common/bounded_json.h"
#include "common/input_error.h"
#include "validation/design_comparison.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// NaN as JSON null, so the file stays valid JSON.
ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }
double number(const nlohmann::json& j) { return j.is_null() ? kNaN : j.get<double>(); }

ordered_json values_json(const ObjectiveValues& v) {
  ordered_json j;
  for (Objective o : all_objectives()) j[objective_name(o)] = number(v.get(o));
  return j;
}
ObjectiveValues values_from(const nlohmann::json& j) {
  ObjectiveValues v;
  for (Objective o : all_objectives()) v.set(o, number(j.at(objective_name(o))));
  return v;
}

// The optimum of one objective under the requirements that do not bound it, or NaN.
double best_alone(const TriangularMdp& mdp, Objective o, const std::vector<Constraint>& requirements) {
  Query q;
  q.optimize = o;
  q.maximize = is_maximized(o);
  for (const Constraint& c : requirements)
    if (c.objective != o) q.constraints.push_back(c);
  const QueryResult r = solve_query(mdp, q);
  return r.status == QueryStatus::optimal ? r.values.get(o) : kNaN;
}

}  // namespace

RequirementAnswers answer_requirements(const TriangularMdp& mdp, const std::vector<Constraint>& requirements,
                                       const std::string& requirements_text) {
  RequirementAnswers a;
  a.requirements_text = requirements_text;
  Query q;
  q.optimize = Objective::e_energy;
  q.constraints = requirements;
  const QueryResult r = solve_query(mdp, q);
  a.feasible = r.status == QueryStatus::optimal;
  a.cheapest = a.feasible ? r.values : ObjectiveValues::unknown();
  a.p_targ_max = best_alone(mdp, Objective::p_targ, requirements);
  a.p_coll_min = best_alone(mdp, Objective::p_coll, requirements);
  return a;
}

DesignResult evaluate_design(const std::string& design_dir, const Design& design, const SweepPlan& plan,
                             std::size_t max_memory_bytes) {
  const fs::path dir(design_dir);
  DesignResult r;
  r.id = design.id;
  r.key = design.key;
  const TriangularMdp mdp = read_mdp_json((dir / "mdp.json").string(), max_memory_bytes);
  r.answers = answer_requirements(mdp, plan.requirements, plan.requirements_text);
  const FrontFile front = read_front_json((dir / "pareto.json").string(), max_memory_bytes);
  r.scenario_name = front.scenario_name;
  r.vertices = front.vertices.size();
  r.sigma_on = front.sigma_on;
  r.sigma_off = front.sigma_off;
  const std::string validation = (dir / "validation.json").string();
  std::ifstream in(validation, std::ios::binary);
  try {
    const nlohmann::json v = nlohmann::json::parse(in);
    r.fidelity_values = json_integer<std::size_t>(v.at("verdict").at("values"), validation, "verdict.values");
    r.fidelity_inconsistent =
        json_integer<std::size_t>(v.at("verdict").at("inconsistent"), validation, "verdict.inconsistent");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(validation, 0, "verdict", std::string("unreadable: ") + e.what());
  }
  return r;
}

void write_design_result(const DesignResult& r, const std::string& design_dir) {
  ordered_json j;
  j["format"] = "tradeoff-sweep-design";
  j["version"] = 1;
  j["id"] = r.id;
  j["key"] = r.key;
  j["scenario_name"] = r.scenario_name;
  j["requirements"] = r.answers.requirements_text;
  j["feasible"] = r.answers.feasible;
  j["cheapest"] = values_json(r.answers.cheapest);
  j["P_targ_max"] = number(r.answers.p_targ_max);
  j["P_coll_min"] = number(r.answers.p_coll_min);
  j["sigma_on"] = r.sigma_on ? values_json(*r.sigma_on) : ordered_json(nullptr);
  j["sigma_off"] = r.sigma_off ? values_json(*r.sigma_off) : ordered_json(nullptr);
  j["vertices"] = r.vertices;
  j["fidelity"] = {{"values", r.fidelity_values}, {"inconsistent", r.fidelity_inconsistent}};
  j["wall_s"] = r.wall_s;
  write_file_atomically((fs::path(design_dir) / kDesignResultFile).string(), j.dump(1) + "\n");
}

std::optional<DesignResult> read_design_result(const std::string& design_dir) {
  std::ifstream in(fs::path(design_dir) / kDesignResultFile, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != "tradeoff-sweep-design" || j.at("version") != 1) return std::nullopt;
    DesignResult r;
    r.id = j.at("id").get<std::string>();
    r.key = j.at("key").get<std::string>();
    r.scenario_name = j.at("scenario_name").get<std::string>();
    r.answers.requirements_text = j.at("requirements").get<std::string>();
    r.answers.feasible = j.at("feasible").get<bool>();
    r.answers.cheapest = values_from(j.at("cheapest"));
    r.answers.p_targ_max = number(j.at("P_targ_max"));
    r.answers.p_coll_min = number(j.at("P_coll_min"));
    if (!j.at("sigma_on").is_null()) r.sigma_on = values_from(j.at("sigma_on"));
    if (!j.at("sigma_off").is_null()) r.sigma_off = values_from(j.at("sigma_off"));
    // A count that is not a non-negative 64-bit integer would be wrapped: not a result of ours.
    for (const nlohmann::json* v : {&j.at("vertices"), &j.at("fidelity").at("values"), &j.at("fidelity").at("inconsistent")})
      if (!v->is_number_unsigned()) return std::nullopt;
    const auto count = [](const nlohmann::json& v) { return v.get<std::size_t>(); };
    r.vertices = count(j.at("vertices"));
    r.fidelity_values = count(j.at("fidelity").at("values"));
    r.fidelity_inconsistent = count(j.at("fidelity").at("inconsistent"));
    r.wall_s = j.at("wall_s").get<double>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace tradeoff::sweep
