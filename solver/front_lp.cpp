#include "solver/front_lp.h"

#include <glpk.h>

#include <limits>
#include <memory>
#include <stdexcept>

namespace tradeoff {
namespace {

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using Prob = std::unique_ptr<glp_prob, ProbDeleter>;

// Rows 1..d: sum_j lambda_j z_jk <= y_k + slack; row d+1: sum lambda = 1.
Prob combination_lp(const std::vector<CostPoint>& points, const CostPoint& y, double slack) {
  glp_term_out(GLP_OFF);
  const int d = static_cast<int>(y.size());
  const int n = static_cast<int>(points.size());
  Prob lp(glp_create_prob());
  glp_add_rows(lp.get(), d + 1);
  for (int k = 0; k < d; ++k) glp_set_row_bnds(lp.get(), k + 1, GLP_UP, 0.0, y[k] + slack);
  glp_set_row_bnds(lp.get(), d + 1, GLP_FX, 1.0, 1.0);
  glp_add_cols(lp.get(), n);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int j = 0; j < n; ++j) {
    if (static_cast<int>(points[j].size()) != d) throw std::invalid_argument("point dimension differs");
    glp_set_col_bnds(lp.get(), j + 1, GLP_LO, 0.0, 0.0);
    for (int k = 0; k <= d; ++k) {
      ia.push_back(k + 1);
      ja.push_back(j + 1);
      ar.push_back(k < d ? points[j][k] : 1.0);
    }
  }
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return lp;
}

bool solve(glp_prob* lp) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;  // with presolve an infeasible problem is reported, not an error
  const int rc = glp_simplex(lp, &parm);
  if (rc == GLP_ENOPFS || rc == GLP_ENODFS) return false;
  if (rc != 0) {
    // Retry without presolve; a failing basis factorization is rare on these small problems.
    parm.presolve = GLP_OFF;
    glp_adv_basis(lp, 0);
    if (glp_simplex(lp, &parm) != 0) throw std::runtime_error("GLPK failed on a small front LP");
  }
  return glp_get_status(lp) == GLP_OPT;
}

}  // namespace

bool in_downward_closure(const std::vector<CostPoint>& points, const CostPoint& y, double tolerance) {
  if (points.empty()) return false;
  Prob lp = combination_lp(points, y, tolerance);
  glp_set_obj_dir(lp.get(), GLP_MIN);
  return solve(lp.get());
}

double max_total_improvement(const std::vector<CostPoint>& points, const CostPoint& y) {
  if (points.empty()) return -std::numeric_limits<double>::infinity();
  Prob lp = combination_lp(points, y, 0.0);
  glp_set_obj_dir(lp.get(), GLP_MIN);  // minimize sum_k c_k, i.e. maximize the improvement
  for (std::size_t j = 0; j < points.size(); ++j) {
    double s = 0.0;
    for (double v : points[j]) s += v;
    glp_set_obj_coef(lp.get(), static_cast<int>(j) + 1, s);
  }
  if (!solve(lp.get())) return -std::numeric_limits<double>::infinity();
  double ysum = 0.0;
  for (double v : y) ysum += v;
  return ysum - glp_get_obj_val(lp.get());
}

}  // namespace tradeoff
