#include "solver/column_generation.h"

#include <glpk.h>

#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "solver/compiled_mdp.h"
#include "solver/evaluator.h"
#include "solver/mixture.h"
#include "solver/weighted_sum.h"

namespace tradeoff {
namespace {

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

struct Column {
  ObjectiveValues values;
  std::vector<std::uint8_t> choice;  // by position
};

struct MasterSolution {
  double objective = 0.0;
  std::vector<double> lambda;
  std::vector<double> row_dual;  // per constraint row
  double convexity_dual = 0.0;
  double t = 0.0;
};

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

class ColumnGeneration {
 public:
  ColumnGeneration(const TriangularMdp& mdp, const Query& q) : mdp_(mdp), m_(mdp), q_(q), oracle_(m_) {}

  QueryResult run() {
    // Scales and the first columns: each constrained / optimized objective's two extremes.
    std::vector<Objective> rows;
    for (const Constraint& c : q_.constraints) rows.push_back(c.objective);
    if (q_.optimize) rows.push_back(*q_.optimize);
    for (Objective o : rows) {
      CostWeights w{};
      w[static_cast<int>(o)] = 1.0;
      const double a = add_priced(w).get(o);
      w[static_cast<int>(o)] = -1.0;
      const double b = add_priced(w).get(o);
      lo_.push_back(std::min(a, b));
      hi_.push_back(std::max(a, b));
      const double r = hi_.back() - lo_.back();
      scale_.push_back(r > 1e-12 * std::max(1.0, std::abs(lo_.back())) ? r : std::max(1.0, std::abs(lo_.back())));
    }
    const std::size_t nc = q_.constraints.size();

    // Phase I: the least uniform relaxation t of the constraints (0 when feasible).
    MasterSolution s = iterate(/*phase_one=*/true);
    QueryResult result;
    if (s.t > 1e-9) {
      result.status = QueryStatus::infeasible;
      for (std::size_t k = 0; k < nc; ++k)
        result.best_alone.push_back(q_.constraints[k].relation == Relation::at_most ? lo_[k] : hi_[k]);
      result.relaxation = s.t;
      result.relaxed = relaxed_constraints(q_.constraints, s.t, scale_);
      result.closest_policy = mix(s.lambda);
      result.closest_values = evaluate_policy(mdp_, result.closest_policy);
      std::ostringstream msg;
      msg << "infeasible: no schedule satisfies every constraint; best reachable alone:";
      for (std::size_t k = 0; k < nc; ++k)
        msg << (k ? "," : "") << " " << objective_name(q_.constraints[k].objective) << " "
            << number_text(result.best_alone[k]);
      result.message = msg.str();
      return result;
    }
    if (q_.optimize) s = iterate(/*phase_one=*/false);
    result.status = QueryStatus::optimal;
    result.policy = mix(s.lambda);
    result.values = evaluate_policy(mdp_, result.policy);
    result.lp_value = q_.optimize ? (q_.maximize ? -s.objective : s.objective) * scale_[nc] : 0.0;
    result.message = q_.optimize ? std::string(q_.maximize ? "maximum " : "minimum ") +
                                       objective_name(*q_.optimize) + " = " + number_text(result.lp_value)
                                 : "achievable";
    return result;
  }

 private:
  // Prices with cost weights `w`, adds the schedule as a column, returns its values.
  ObjectiveValues add_priced(const CostWeights& w) {
    Column c;
    oracle_.solve(w, CostWeights{}, c.choice);
    c.values = evaluate_deterministic(m_, c.choice);
    columns_.push_back(std::move(c));
    return columns_.back().values;
  }

  // Coefficient of a column in the master's constraint row k (scaled).
  double row_coef(std::size_t k, const ObjectiveValues& v) const {
    return v.get(q_.constraints[k].objective) / scale_[k];
  }
  // Coefficient in the master objective (phase II; maximization is a negated minimization).
  double obj_coef(const ObjectiveValues& v) const {
    const std::size_t t = q_.constraints.size();
    const double c = v.get(*q_.optimize) / scale_[t];
    return q_.maximize ? -c : c;
  }

  MasterSolution solve_master(bool phase_one) const {
    glp_term_out(GLP_OFF);
    std::unique_ptr<glp_prob, ProbDeleter> lp(glp_create_prob());
    const int nc = static_cast<int>(q_.constraints.size());
    const int n = static_cast<int>(columns_.size());
    glp_add_rows(lp.get(), nc + 1);
    for (int k = 0; k < nc; ++k) {
      const double b = q_.constraints[k].bound / scale_[k];
      if (q_.constraints[k].relation == Relation::at_most)
        glp_set_row_bnds(lp.get(), k + 1, GLP_UP, 0.0, b);
      else
        glp_set_row_bnds(lp.get(), k + 1, GLP_LO, b, 0.0);
    }
    glp_set_row_bnds(lp.get(), nc + 1, GLP_FX, 1.0, 1.0);
    glp_add_cols(lp.get(), n + (phase_one ? 1 : 0));
    std::vector<int> ia(1), ja(1);
    std::vector<double> ar(1);
    for (int j = 0; j < n; ++j) {
      glp_set_col_bnds(lp.get(), j + 1, GLP_LO, 0.0, 0.0);
      for (int k = 0; k < nc; ++k) {
        ia.push_back(k + 1);
        ja.push_back(j + 1);
        ar.push_back(row_coef(k, columns_[j].values));
      }
      ia.push_back(nc + 1);
      ja.push_back(j + 1);
      ar.push_back(1.0);
      glp_set_obj_coef(lp.get(), j + 1, phase_one || !q_.optimize ? 0.0 : obj_coef(columns_[j].values));
    }
    if (phase_one) {
      glp_set_col_bnds(lp.get(), n + 1, GLP_LO, 0.0, 0.0);
      glp_set_obj_coef(lp.get(), n + 1, 1.0);
      for (int k = 0; k < nc; ++k) {
        ia.push_back(k + 1);
        ja.push_back(n + 1);
        ar.push_back(q_.constraints[k].relation == Relation::at_most ? -1.0 : 1.0);
      }
    }
    glp_set_obj_dir(lp.get(), GLP_MIN);
    glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    if (glp_simplex(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT)
      throw std::runtime_error("GLPK failed on the column-generation master LP");
    MasterSolution s;
    s.objective = glp_get_obj_val(lp.get());
    for (int j = 0; j < n; ++j) s.lambda.push_back(std::max(0.0, glp_get_col_prim(lp.get(), j + 1)));
    for (int k = 0; k < nc; ++k) s.row_dual.push_back(glp_get_row_dual(lp.get(), k + 1));
    s.convexity_dual = glp_get_row_dual(lp.get(), nc + 1);
    s.t = phase_one ? glp_get_col_prim(lp.get(), n + 1) : 0.0;
    return s;
  }

  // Column generation to optimality: price with reduced costs c_j - sum_k y_k a_kj - mu. The
  // phase II master has no t column; it is feasible because phase I ended with t = 0.
  MasterSolution iterate(bool phase_one) {
    MasterSolution s;
    for (int iteration = 0; iteration < 100000; ++iteration) {
      s = solve_master(phase_one);
      if (phase_one && s.t <= 1e-12) break;
      // Reduced cost as a linear function of the five values, then as weights on costs.
      std::array<double, 5> coef{};
      for (std::size_t k = 0; k < q_.constraints.size(); ++k)
        coef[static_cast<int>(q_.constraints[k].objective)] -= s.row_dual[k] / scale_[k];
      if (!phase_one && q_.optimize) {
        const double c = 1.0 / scale_[q_.constraints.size()];
        coef[static_cast<int>(*q_.optimize)] += q_.maximize ? -c : c;
      }
      CostWeights w{};
      for (Objective o : all_objectives())
        w[static_cast<int>(o)] = is_maximized(o) ? -coef[static_cast<int>(o)] : coef[static_cast<int>(o)];
      const ObjectiveValues v = add_priced(w);
      double reduced = -s.convexity_dual;
      for (Objective o : all_objectives()) reduced += coef[static_cast<int>(o)] * v.get(o);
      if (reduced > -1e-12 * (1.0 + std::abs(s.objective))) {
        columns_.pop_back();
        break;
      }
    }
    return s;
  }

  Policy mix(const std::vector<double>& lambda) const {
    std::vector<std::vector<std::uint8_t>> choices;
    std::vector<double> weights;
    double total = 0.0;
    for (std::size_t j = 0; j < lambda.size(); ++j)
      if (lambda[j] > 1e-15) {
        choices.push_back(to_states(m_, columns_[j].choice));
        weights.push_back(lambda[j]);
        total += lambda[j];
      }
    for (double& w : weights) w /= total;
    return mixture_policy(mdp_, choices, weights);
  }

  const TriangularMdp& mdp_;
  CompiledMdp m_;
  Query q_;
  WeightedSumOracle oracle_;
  std::vector<Column> columns_;
  std::vector<double> lo_, hi_, scale_;
};

}  // namespace

QueryResult solve_query_by_columns(const TriangularMdp& mdp, const Query& query) {
  return ColumnGeneration(mdp, query).run();
}

}  // namespace tradeoff
