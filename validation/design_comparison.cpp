#include "validation/design_comparison.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/bounded_json.h"
#include "common/input_error.h"
#include "solver/pareto_json_check.h"
#include "common/one_line_text.h"
#include "solver/front_lp.h"
#include "solver/pareto_report.h"
#include "solver/query.h"

namespace tradeoff {
namespace {

ObjectiveValues values_from(const nlohmann::json& j, const std::string& path) {
  ObjectiveValues v;
  for (Objective o : all_objectives()) {
    if (!j.contains(objective_name(o)) || !j[objective_name(o)].is_number())
      throw InputError(path, 0, objective_name(o), "expected a number in the vertex values");
    v.set(o, j[objective_name(o)].get<double>());
  }
  return v;
}

std::vector<Constraint> duration_constraints(const DurationBound& b) {
  std::vector<Constraint> c = {{Objective::e_duration, Relation::at_most, b.duration_s}};
  if (b.equality) c.push_back({Objective::e_duration, Relation::at_least, b.duration_s});
  return c;
}

DesignAnswer answer(const TriangularMdp& mdp, const DurationBound& bound) {
  DesignAnswer a;
  Query qt;
  qt.optimize = Objective::p_targ;
  qt.maximize = true;
  qt.constraints = duration_constraints(bound);
  const QueryResult rt = solve_query(mdp, qt);
  if (rt.status != QueryStatus::optimal) return a;
  a.feasible = true;
  a.p_targ_max = rt.values.p_targ;
  Query qc;
  qc.optimize = Objective::p_coll;
  qc.constraints = duration_constraints(bound);
  const QueryResult rc = solve_query(mdp, qc);
  a.p_coll_min = rc.status == QueryStatus::optimal ? rc.values.p_coll : rt.values.p_coll;
  Query qe;
  qe.optimize = Objective::e_energy;
  qe.constraints = duration_constraints(bound);
  qe.constraints.push_back({Objective::p_targ, Relation::at_least, a.p_targ_max - 1e-9});
  const QueryResult re = solve_query(mdp, qe);
  const ObjectiveValues& best = re.status == QueryStatus::optimal ? re.values : rt.values;
  a.energy_j = best.energy_j;
  a.p_coll_at_best = best.p_coll;
  a.duration_s = best.duration_s;
  return a;
}

std::string verdict(const DesignAnswer& a, const DesignAnswer& b) {
  if (!a.feasible && !b.feasible) return "neither feasible";
  if (!b.feasible) return "only A feasible";
  if (!a.feasible) return "only B feasible";
  const double tp = 1e-9, te = 1e-6;
  const int ta = a.p_targ_max > b.p_targ_max + tp ? 1 : (b.p_targ_max > a.p_targ_max + tp ? -1 : 0);
  const int ca = a.p_coll_min < b.p_coll_min - tp ? 1 : (b.p_coll_min < a.p_coll_min - tp ? -1 : 0);
  const int ea = a.energy_j < b.energy_j - te ? 1 : (b.energy_j < a.energy_j - te ? -1 : 0);
  const bool a_ge = ta >= 0 && ca >= 0 && ea >= 0, b_ge = ta <= 0 && ca <= 0 && ea <= 0;
  if (a_ge && b_ge) return "equal";
  if (a_ge) return "A dominates";
  if (b_ge) return "B dominates";
  return "trade-off";
}

// Vertices of `y` weakly dominated by the downward closure of `x`'s vertices, in costs
// normalized by the joint range of both fronts.
std::size_t dominated_count(const FrontFile& x, const FrontFile& y, const std::vector<Objective>& objs) {
  std::vector<double> lo(objs.size(), INFINITY), hi(objs.size(), -INFINITY);
  for (const FrontFile* f : {&x, &y})
    for (const ObjectiveValues& v : f->vertices)
      for (std::size_t k = 0; k < objs.size(); ++k) {
        lo[k] = std::min(lo[k], v.cost(objs[k]));
        hi[k] = std::max(hi[k], v.cost(objs[k]));
      }
  auto norm = [&](const ObjectiveValues& v) {
    CostPoint p(objs.size());
    for (std::size_t k = 0; k < objs.size(); ++k) {
      const double r = hi[k] - lo[k];
      p[k] = r > 0 ? (v.cost(objs[k]) - lo[k]) / r : 0.0;
    }
    return p;
  };
  std::vector<CostPoint> pts;
  for (const ObjectiveValues& v : x.vertices) pts.push_back(norm(v));
  std::size_t n = 0;
  if (pts.empty()) return 0;
  for (const ObjectiveValues& v : y.vertices) n += in_downward_closure(pts, norm(v), 1e-9) ? 1 : 0;
  return n;
}

std::string p4(double v) { return fmt::format("{:.4f}", v); }

}  // namespace

FrontFile read_front_json(const std::string& path, std::size_t max_memory_bytes) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot be read (run `tradeoff run` or `tradeoff pareto` first)");
  check_json_file_memory(path, max_memory_bytes);
  const nlohmann::json root = parse_bounded_json<nlohmann::json>(in, path);
  check_pareto_json_numbering(root, path);
  FrontFile f;
  f.scenario_name = root.value("scenario_name", std::string());
  if (!root.contains("objectives") || !root["objectives"].is_array())
    throw InputError(path, 0, "objectives", "expected an array of objective names");
  std::vector<std::string> names;
  for (const auto& n : root["objectives"]) {
    if (!n.is_string()) throw InputError(path, 0, "objectives", "expected objective names");
    names.push_back(n.get<std::string>());
  }
  f.objectives = parse_objectives(names, path, "objectives");
  if (!root.contains("vertices") || !root["vertices"].is_array())
    throw InputError(path, 0, "vertices", "expected an array");
  for (const auto& v : root["vertices"]) {
    if (!v.is_object() || !v.contains("values")) throw InputError(path, 0, "vertices", "expected vertices with values");
    f.vertices.push_back(values_from(v["values"], path));
  }
  if (root.contains("sigma_on") && root["sigma_on"].is_object()) f.sigma_on = values_from(root["sigma_on"]["values"], path);
  if (root.contains("sigma_off") && root["sigma_off"].is_object())
    f.sigma_off = values_from(root["sigma_off"]["values"], path);
  return f;
}

std::string DurationBound::text() const {
  return fmt::format("E_duration {} {} s", equality ? "=" : "<=", plain_decimal(duration_s, 6));
}

std::vector<DurationBound> parse_duration_bounds(const std::string& text, const std::string& field) {
  std::vector<DurationBound> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    DurationBound b;
    std::string num = item;
    if (num.rfind("<=", 0) == 0) {
      num = num.substr(2);
    } else if (num.rfind("=", 0) == 0) {
      b.equality = true;
      num = num.substr(1);
    }
    try {
      std::size_t used = 0;
      b.duration_s = std::stod(num, &used);
      if (used != num.size() || !(b.duration_s > 0)) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InputError("command line", 0, field, "expected bounds like <=130,<=120,=90 (seconds), got \"" + item + "\"");
    }
    out.push_back(b);
  }
  if (out.empty()) throw InputError("command line", 0, field, "no bound given");
  return out;
}

namespace {

// Rounded up to three significant digits: 129.3 -> 130, 60.31 -> 60.4.
double round_up_three_digits(double v) {
  if (!(v > 0.0)) return v;
  const double step = std::pow(10.0, std::floor(std::log10(v)) - 2.0);
  // A value already on the grid (up to rounding) stays where it is.
  const double steps = v / step;
  return (std::abs(steps - std::round(steps)) < 1e-9 ? std::round(steps) : std::ceil(steps)) * step;
}

}  // namespace

std::vector<DurationBound> default_duration_bounds(const FrontFile& a, const FrontFile& b) {
  if (a.vertices.empty() || b.vertices.empty()) return {};
  auto shortest = [](const FrontFile& f) {
    double d = INFINITY;
    for (const ObjectiveValues& v : f.vertices) d = std::min(d, v.duration_s);
    return d;
  };
  double longest = 0.0;
  for (const FrontFile* f : {&a, &b})
    for (const ObjectiveValues& v : f->vertices) longest = std::max(longest, v.duration_s);
  const double hi = round_up_three_digits(longest);
  const double lo = std::min(hi, round_up_three_digits(std::max(shortest(a), shortest(b))));
  const double mid = round_up_three_digits((lo + hi) / 2.0);
  std::vector<DurationBound> out = {{hi, false}};
  if (mid < hi && mid > lo) out.push_back({mid, false});
  out.push_back({lo, true});
  return out;
}

Comparison compare_designs(const TriangularMdp& mdp_a, const FrontFile& front_a, const TriangularMdp& mdp_b,
                           const FrontFile& front_b, const std::vector<DurationBound>& bounds) {
  Comparison c;
  c.name_a = front_a.scenario_name;
  c.name_b = front_b.scenario_name;
  for (const DurationBound& b : bounds) {
    ComparisonRow row;
    row.bound = b;
    row.a = answer(mdp_a, b);
    row.b = answer(mdp_b, b);
    row.verdict = verdict(row.a, row.b);
    c.rows.push_back(row);
  }
  // Compare the fronts on the objectives both optimize.
  std::vector<Objective> common;
  for (Objective o : front_a.objectives)
    if (std::find(front_b.objectives.begin(), front_b.objectives.end(), o) != front_b.objectives.end()) common.push_back(o);
  c.front_objectives = common;
  c.a_vertices = front_a.vertices.size();
  c.b_vertices = front_b.vertices.size();
  c.a_dominated_by_b = dominated_count(front_b, front_a, common);
  c.b_dominated_by_a = dominated_count(front_a, front_b, common);
  return c;
}

std::string comparison_markdown(const Comparison& c) {
  std::string s = fmt::format("# Design comparison: A = {}, B = {}\n\n", markdown_text(c.name_a),
                              markdown_text(c.name_b));
  s += "For each bound on the expected duration: the largest P_targ, the smallest P_coll, and the least "
       "E_energy among the schedules reaching that P_targ (with its P_coll), each an exact LP over the "
       "design's MDP.\n\n";
  if (!c.bounds_origin.empty()) s += c.bounds_origin + "\n\n";
  s += "| duration bound | design | max P_targ | min P_coll | E_energy [J] at max P_targ | P_coll there | "
       "E_duration [s] there | verdict |\n|---|---|---:|---:|---:|---:|---:|---|\n";
  for (const ComparisonRow& r : c.rows)
    for (int k = 0; k < 2; ++k) {
      const DesignAnswer& d = k == 0 ? r.a : r.b;
      const std::string name = fmt::format("{} {}", k == 0 ? "A" : "B", markdown_text(k == 0 ? c.name_a : c.name_b));
      if (!d.feasible)
        s += fmt::format("| {} | {} | infeasible | | | | | {} |\n", r.bound.text(), name, k == 0 ? r.verdict : "");
      else
        s += fmt::format("| {} | {} | {} | {} | {:.1f} | {} | {:.1f} | {} |\n", r.bound.text(), name, p4(d.p_targ_max),
                         p4(d.p_coll_min), d.energy_j, p4(d.p_coll_at_best), d.duration_s, k == 0 ? r.verdict : "");
    }
  // A vertex "reached" by the other front is matched or beaten by a point of it. When one design
  // dominates, the other's front can reach its vertices only where the fronts touch (a vertex on
  // the dominating front that a point of the dominated one beat would not be Pareto-optimal), so
  // the counts are worded as ties there, never as the dominated design being better.
  std::string names;
  for (Objective o : c.front_objectives) names += (names.empty() ? "" : ", ") + std::string(objective_name(o));
  s += fmt::format("\nFronts, on the objectives both optimize ({}): a vertex is reached by the other front when some "
                   "point of that front is at least as good in all of them. B's front reaches {} of A's {} vertices; "
                   "A's front reaches {} of B's {}.\n",
                   names, c.a_dominated_by_b, c.a_vertices, c.b_dominated_by_a, c.b_vertices);
  auto dominance = [](const char* winner, const char* loser, std::size_t loser_vertices, std::size_t ties) {
    std::string t = fmt::format("{} dominates {}: {}'s front reaches all {} of {}'s vertices, so every trade-off {} "
                                "achieves, {} achieves as well or better.",
                                winner, loser, winner, loser_vertices, loser, loser, winner);
    if (ties == 1)
      t += fmt::format(" The 1 of {}'s vertices that {}'s front reaches is a point both designs achieve (the fronts "
                       "touch there), not one where {} is better.",
                       winner, loser, loser);
    else if (ties > 1)
      t += fmt::format(" The {} of {}'s vertices that {}'s front reaches are points both designs achieve (the fronts "
                       "touch there), not ones where {} is better.",
                       ties, winner, loser, loser);
    return t + "\n";
  };
  const bool a_all = c.a_dominated_by_b == c.a_vertices, b_all = c.b_dominated_by_a == c.b_vertices;
  if (a_all && b_all)
    s += "The fronts coincide: each reaches every vertex of the other.\n";
  else if (b_all)
    s += dominance("A", "B", c.b_vertices, c.a_dominated_by_b);
  else if (a_all)
    s += dominance("B", "A", c.a_vertices, c.b_dominated_by_a);
  else
    s += fmt::format("Neither front dominates the other on all of these objectives: {} of A's {} vertices {} out of "
                     "reach of B's front and {} of B's {} out of reach of A's, so each design has trade-offs the other "
                     "cannot match. (The verdicts above compare only the answers under each duration bound.)\n",
                     c.a_vertices - c.a_dominated_by_b, c.a_vertices, c.a_vertices - c.a_dominated_by_b == 1 ? "is" : "are",
                     c.b_vertices - c.b_dominated_by_a, c.b_vertices);
  return s;
}

void write_comparison_csv(const Comparison& c, std::ostream& out) {
  out << "bound,design,scenario,feasible,max_P_targ,min_P_coll,E_energy_at_max_P_targ,P_coll_at_max_P_targ,"
         "E_duration_at_max_P_targ,verdict\n";
  for (const ComparisonRow& r : c.rows)
    for (int k = 0; k < 2; ++k) {
      const DesignAnswer& d = k == 0 ? r.a : r.b;
      out << '"' << r.bound.text() << "\"," << (k == 0 ? "A" : "B") << ',' << csv_field(k == 0 ? c.name_a : c.name_b) << ','
          << (d.feasible ? "yes" : "no") << ',' << plain_decimal(d.p_targ_max) << ',' << plain_decimal(d.p_coll_min)
          << ',' << plain_decimal(d.energy_j) << ',' << plain_decimal(d.p_coll_at_best) << ','
          << plain_decimal(d.duration_s) << ',' << r.verdict << '\n';
    }
}

}  // namespace tradeoff
