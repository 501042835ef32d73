#include "solver/query.h"

#include <glpk.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "solver/column_generation.h"
#include "solver/compiled_mdp.h"
#include "solver/evaluator.h"
#include "solver/weighted_sum.h"

namespace tradeoff {
namespace {

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using Prob = std::unique_ptr<glp_prob, ProbDeleter>;

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

// Best and worst value of one objective over all schedules (two backward passes).
std::pair<double, double> objective_extremes(const CompiledMdp& m, Objective o) {
  WeightedSumOracle oracle(m);
  std::vector<std::uint8_t> choice;
  CostWeights w{};
  w[static_cast<int>(o)] = 1.0;
  oracle.solve(w, CostWeights{}, choice);
  const double a = evaluate_deterministic(m, choice).get(o);
  w[static_cast<int>(o)] = -1.0;
  oracle.solve(w, CostWeights{}, choice);
  const double b = evaluate_deterministic(m, choice).get(o);
  return {std::min(a, b), std::max(a, b)};
}

// Coefficient of choice c in objective o's linear form over occupation measures: rewards per
// choice; reaching coll / targ is the flow through that state, i.e. the sum of its choices.
double coefficient(const CompiledMdp& m, std::uint32_t c, Objective o) {
  switch (o) {
    case Objective::e_energy: return m.energy_j(c);
    case Objective::e_energy_loc: return m.energy_loc_j(c);
    case Objective::e_duration: return m.duration_s(c);
    case Objective::p_coll: return m.choice_state(c) == m.coll() ? 1.0 : 0.0;
    case Objective::p_targ: return m.choice_state(c) == m.targ() ? 1.0 : 0.0;
  }
  return 0.0;
}

class OccupationLp {
 public:
  OccupationLp(const CompiledMdp& m, const std::vector<Objective>& rows, const std::vector<double>& scale)
      : m_(m) {
    glp_term_out(GLP_OFF);
    lp_.reset(glp_create_prob());
    // Only states reachable from the initial state take part.
    std::vector<char> reach(m.state_count(), 0);
    reach[m.initial()] = 1;
    for (std::uint32_t p = m.initial(); p < m.state_count(); ++p)
      if (reach[p])
        for (std::uint32_t c = m.choice_begin(p); c < m.choice_end(p); ++c)
          for (std::uint32_t t = m.trans_begin(c); t < m.trans_end(c); ++t) reach[m.trans_target(t)] = 1;
    state_row_.assign(m.state_count(), 0);
    int row = 0;
    for (std::uint32_t p = 0; p < m.state_count(); ++p)
      if (reach[p]) state_row_[p] = ++row;
    const int flow_rows = row;
    glp_add_rows(lp_.get(), flow_rows + static_cast<int>(rows.size()));
    for (std::uint32_t p = 0; p < m.state_count(); ++p)
      if (reach[p]) {
        const double rhs = p == m.initial() ? 1.0 : 0.0;
        glp_set_row_bnds(lp_.get(), state_row_[p], GLP_FX, rhs, rhs);
      }
    std::vector<int> ia(1), ja(1);
    std::vector<double> ar(1);
    col_of_.assign(m.choice_count(), 0);
    int col = 0;
    for (std::uint32_t p = 0; p < m.state_count(); ++p) {
      if (!reach[p]) continue;
      for (std::uint32_t c = m.choice_begin(p); c < m.choice_end(p); ++c) {
        col_of_[c] = ++col;
        ia.push_back(state_row_[p]);
        ja.push_back(col);
        ar.push_back(1.0);
        for (std::uint32_t t = m.trans_begin(c); t < m.trans_end(c); ++t) {
          ia.push_back(state_row_[m.trans_target(t)]);
          ja.push_back(col);
          ar.push_back(-m.trans_probability(t));
        }
        for (std::size_t k = 0; k < rows.size(); ++k) {
          const double a = coefficient(m, c, rows[k]) / scale[k];
          if (a != 0.0) {
            ia.push_back(flow_rows + 1 + static_cast<int>(k));
            ja.push_back(col);
            ar.push_back(a);
          }
        }
      }
    }
    glp_add_cols(lp_.get(), col);
    for (int j = 1; j <= col; ++j) glp_set_col_bnds(lp_.get(), j, GLP_LO, 0.0, 0.0);
    glp_load_matrix(lp_.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
    first_objective_row_ = flow_rows + 1;
    columns_ = col;
  }

  glp_prob* lp() { return lp_.get(); }
  int objective_row(std::size_t k) const { return first_objective_row_ + static_cast<int>(k); }
  int columns() const { return columns_; }

  // Solves; returns true if an optimal solution was found, false if infeasible.
  bool solve() {
    glp_scale_prob(lp_.get(), GLP_SF_AUTO);
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_ON;
    int rc = glp_simplex(lp_.get(), &parm);
    if (rc == GLP_ENOPFS) return false;
    if (rc != 0) {
      parm.presolve = GLP_OFF;
      glp_adv_basis(lp_.get(), 0);
      rc = glp_simplex(lp_.get(), &parm);
      if (rc != 0) throw std::runtime_error("GLPK failed on the occupation-measure LP (code " + std::to_string(rc) + ")");
    }
    const int status = glp_get_status(lp_.get());
    if (status == GLP_NOFEAS || status == GLP_INFEAS) return false;
    if (status != GLP_OPT) throw std::runtime_error("GLPK: the occupation-measure LP has no optimum");
    return true;
  }

  std::vector<double> occupation() const {
    std::vector<double> x(m_.choice_count(), 0.0);
    for (std::uint32_t c = 0; c < m_.choice_count(); ++c)
      if (col_of_[c]) x[c] = glp_get_col_prim(lp_.get(), col_of_[c]);
    return x;
  }

 private:
  const CompiledMdp& m_;
  Prob lp_;
  std::vector<int> state_row_, col_of_;
  int first_objective_row_ = 0, columns_ = 0;
};

void set_constraint_row(glp_prob* lp, int row, const Constraint& c, double scale) {
  const double b = c.bound / scale;
  if (c.relation == Relation::at_most)
    glp_set_row_bnds(lp, row, GLP_UP, 0.0, b);
  else
    glp_set_row_bnds(lp, row, GLP_LO, b, 0.0);
}

// Objectives in the order the closest point settles them, each with its better direction: the
// optimized one, the constrained ones, then the further ones asked for (each once).
std::vector<std::pair<Objective, bool>> settling_order(const Query& q) {
  std::vector<std::pair<Objective, bool>> order;
  auto add = [&](Objective o, bool maximize) {
    for (const auto& [p, m] : order)
      if (p == o) return;
    order.emplace_back(o, maximize);
  };
  if (q.optimize) add(*q.optimize, q.maximize);
  for (const Constraint& c : q.constraints) add(c.objective, c.relation == Relation::at_least);
  for (Objective o : q.closest_not_dominated_in) add(o, is_maximized(o));
  return order;
}

// The least relaxation only fixes how far the constraints move; GLPK then returns any schedule
// of that relaxed set, possibly one that costs more than another with the same probabilities.
// Optimizing each objective in turn, keeping the ones before at their optimum, gives the
// lexicographic optimum, which no point of the relaxed set dominates in those objectives; a
// point dominating it there would meet the relaxed constraints too, so none exists at all.
void settle_closest(const TriangularMdp& mdp, const Query& query, QueryResult& r) {
  const CompiledMdp m(mdp);
  Query stage;
  stage.constraints = r.relaxed;
  for (const auto& [o, maximize] : settling_order(query)) {
    stage.optimize = o;
    stage.maximize = maximize;
    const QueryResult s = mdp.choice_count() > kOccupationLpMaxChoices ? solve_query_by_columns(mdp, stage)
                                                                       : solve_query_by_occupation(mdp, stage);
    // The relaxed set is not empty, so only rounding can make a stage infeasible: keep the last.
    if (s.status != QueryStatus::optimal) break;
    r.closest_policy = s.policy;
    r.closest_values = s.values;
    const auto [lo, hi] = objective_extremes(m, o);
    const double slack = 1e-9 * (hi - lo > 0.0 ? hi - lo : std::max(1.0, std::abs(lo)));
    const double v = s.values.get(o);
    stage.constraints.push_back(maximize ? Constraint{o, Relation::at_least, v - slack}
                                         : Constraint{o, Relation::at_most, v + slack});
  }
}

}  // namespace

std::vector<Constraint> relaxed_constraints(const std::vector<Constraint>& constraints, double relaxation,
                                            const std::vector<double>& scale) {
  std::vector<Constraint> out = constraints;
  for (std::size_t k = 0; k < out.size(); ++k) {
    // A hair beyond the relaxation, so that the least relaxation's own schedules meet them
    // despite GLPK's rounding.
    const double shift = (relaxation + 1e-9) * scale[k];
    out[k].bound += out[k].relation == Relation::at_most ? shift : -shift;
  }
  return out;
}

std::vector<Constraint> parse_constraints(const std::string& text, const std::string& source,
                                          const std::string& field) {
  std::vector<Constraint> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    struct Op {
      const char* text;
      Relation rel;
    };
    const Op ops[] = {{">=", Relation::at_least}, {"=>", Relation::at_least},
                      {"<=", Relation::at_most}, {"=<", Relation::at_most}};
    std::size_t pos = std::string::npos;
    Relation rel = Relation::at_most;
    for (const Op& op : ops) {
      pos = item.find(op.text);
      if (pos != std::string::npos) {
        rel = op.rel;
        break;
      }
    }
    if (pos == std::string::npos)
      throw InputError(source, 0, field, "expected NAME>=VALUE or NAME<=VALUE, got \"" + item + "\"");
    const std::string name = trim(item.substr(0, pos));
    const std::string value = trim(item.substr(pos + 2));
    auto o = objective_from_name(name);
    if (!o)
      throw InputError(source, 0, field, "unknown objective \"" + name +
                                             "\" (expected P_targ, P_coll, E_energy, E_energy_loc or E_duration)");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !std::isfinite(v))
      throw InputError(source, 0, field, "expected a number after \"" + name + "\", got \"" + value + "\"");
    out.push_back({*o, rel, v});
  }
  if (out.empty()) throw InputError(source, 0, field, "no constraint given");
  return out;
}

std::string constraint_text(const Constraint& c) {
  return std::string(objective_name(c.objective)) + (c.relation == Relation::at_most ? "<=" : ">=") +
         number_text(c.bound);
}

Query achievability_query(const std::vector<Objective>& objectives, const ObjectiveValues& point) {
  Query q;
  for (Objective o : objectives)
    q.constraints.push_back({o, is_maximized(o) ? Relation::at_least : Relation::at_most, point.get(o)});
  return q;
}

const char* query_status_name(QueryStatus s) { return s == QueryStatus::optimal ? "optimal" : "infeasible"; }

QueryResult solve_query(const TriangularMdp& mdp, const Query& query) {
  QueryResult r = mdp.choice_count() > kOccupationLpMaxChoices ? solve_query_by_columns(mdp, query)
                                                               : solve_query_by_occupation(mdp, query);
  if (r.status == QueryStatus::infeasible) settle_closest(mdp, query, r);
  return r;
}

QueryResult solve_query_by_occupation(const TriangularMdp& mdp, const Query& query) {
  CompiledMdp m(mdp);
  // Rows: one per constraint, then the optimized objective; each scaled by its objective's
  // range over all schedules, so that energies of 1e4 J sit beside probabilities of 1e-3.
  std::vector<Objective> rows;
  for (const Constraint& c : query.constraints) rows.push_back(c.objective);
  if (query.optimize) rows.push_back(*query.optimize);
  std::vector<double> scale, lo, hi;
  for (Objective o : rows) {
    auto [a, b] = objective_extremes(m, o);
    lo.push_back(a);
    hi.push_back(b);
    const double r = b - a;
    scale.push_back(r > 1e-12 * std::max(1.0, std::abs(a)) ? r : std::max(1.0, std::abs(a)));
  }
  const std::size_t nc = query.constraints.size();

  QueryResult result;
  OccupationLp lp(m, rows, scale);
  for (std::size_t k = 0; k < nc; ++k) set_constraint_row(lp.lp(), lp.objective_row(k), query.constraints[k], scale[k]);
  if (query.optimize) {
    glp_set_row_bnds(lp.lp(), lp.objective_row(nc), GLP_FR, 0.0, 0.0);
    glp_set_obj_dir(lp.lp(), query.maximize ? GLP_MAX : GLP_MIN);
    // The objective is the scaled row itself: sum over its coefficients.
    for (int j = 1; j <= lp.columns(); ++j) glp_set_obj_coef(lp.lp(), j, 0.0);
    const int row = lp.objective_row(nc);
    const int len = glp_get_mat_row(lp.lp(), row, nullptr, nullptr);
    std::vector<int> ind(len + 1);
    std::vector<double> val(len + 1);
    glp_get_mat_row(lp.lp(), row, ind.data(), val.data());
    for (int t = 1; t <= len; ++t) glp_set_obj_coef(lp.lp(), ind[t], val[t]);
  }
  if (lp.solve()) {
    const std::vector<double> x = lp.occupation();
    const std::vector<double> prob = probabilities_from_occupation(m, x);
    result.status = QueryStatus::optimal;
    result.values = evaluate_randomized(m, prob);
    result.policy = policy_from_compiled(m, mdp, prob);
    result.lp_value = query.optimize ? glp_get_obj_val(lp.lp()) * scale[nc] : 0.0;
    result.message = query.optimize ? std::string(query.maximize ? "maximum " : "minimum ") +
                                          objective_name(*query.optimize) + " = " + number_text(result.lp_value)
                                    : "achievable";
    return result;
  }

  // Infeasible: what each constrained objective can reach, and the least uniform relaxation.
  result.status = QueryStatus::infeasible;
  for (std::size_t k = 0; k < nc; ++k)
    result.best_alone.push_back(query.constraints[k].relation == Relation::at_most ? lo[k] : hi[k]);
  OccupationLp relax(m, rows, scale);
  const int t_col = glp_add_cols(relax.lp(), 1);
  glp_set_col_bnds(relax.lp(), t_col, GLP_LO, 0.0, 0.0);
  for (std::size_t k = 0; k < nc; ++k) {
    const int row = relax.objective_row(k);
    set_constraint_row(relax.lp(), row, query.constraints[k], scale[k]);
    const int len = glp_get_mat_row(relax.lp(), row, nullptr, nullptr);
    std::vector<int> ind(len + 2);
    std::vector<double> val(len + 2);
    glp_get_mat_row(relax.lp(), row, ind.data(), val.data());
    ind[len + 1] = t_col;
    val[len + 1] = query.constraints[k].relation == Relation::at_most ? -1.0 : 1.0;
    glp_set_mat_row(relax.lp(), row, len + 1, ind.data(), val.data());
  }
  if (query.optimize) glp_set_row_bnds(relax.lp(), relax.objective_row(nc), GLP_FR, 0.0, 0.0);
  glp_set_obj_dir(relax.lp(), GLP_MIN);
  glp_set_obj_coef(relax.lp(), t_col, 1.0);
  if (!relax.solve()) throw std::runtime_error("GLPK: the relaxed query LP is infeasible (a bug)");
  result.relaxation = glp_get_col_prim(relax.lp(), t_col);
  result.relaxed = relaxed_constraints(query.constraints, result.relaxation, scale);
  const std::vector<double> prob = probabilities_from_occupation(m, relax.occupation());
  result.closest_values = evaluate_randomized(m, prob);
  result.closest_policy = policy_from_compiled(m, mdp, prob);
  std::ostringstream msg;
  msg << "infeasible: no schedule satisfies every constraint; best reachable alone:";
  for (std::size_t k = 0; k < nc; ++k)
    msg << (k ? "," : "") << " " << objective_name(query.constraints[k].objective) << " "
        << number_text(result.best_alone[k]);
  result.message = msg.str();
  return result;
}

}  // namespace tradeoff
