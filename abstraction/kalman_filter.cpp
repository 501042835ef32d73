#include "abstraction/kalman_filter.h"

#include <limits>
#include <stdexcept>

namespace tradeoff {
namespace {

// One period of the recursion from an a-posteriori P to the next a-posteriori P.
Cov riccati_period(const Cov& P, const Cov& F, const Cov& Qd, const MeasurementModel& m) {
  Cov Pm = P;
  for (int k = 0; k < m.period_steps; ++k) covariance_predict(Pm, F, Qd);
  Cov Pp = Pm;
  covariance_update(Pp, m);
  return Pp;
}

}  // namespace

void covariance_predict(Cov& P, const Cov& F, const Cov& Qd) {
  P = F * P * F.transpose() + Qd;
}

Cov covariance_update(Cov& P, double sigma) {
  const int n = static_cast<int>(P.rows());
  Cov S = P;
  S.diagonal().array() += sigma * sigma;
  // K = P S^-1; S is symmetric positive definite unless both P and sigma vanish, and then the
  // measurement is exact and the filter takes it as it is (K = I, P = 0).
  const Eigen::LLT<Cov> llt(S);
  if (llt.info() != Eigen::Success || sigma == 0.0) {
    if (sigma == 0.0) {
      P.setZero();
      return Cov::Identity(n, n);
    }
  }
  const Cov K = llt.solve(P).transpose();
  Cov P_next = (Cov::Identity(n, n) - K) * P;
  P = 0.5 * (P_next + P_next.transpose());
  return K;
}

Cov covariance_update(Cov& P, const MeasurementModel& m) {
  // H = I with one sigma: the original form, kept as it was so that its results stay bit for bit.
  if (m.is_full_uniform()) return covariance_update(P, m.sigma[0]);
  const int n = static_cast<int>(P.rows());
  if (m.dim != n) throw std::invalid_argument("covariance_update: the measurement model's dimension differs from P's");
  std::array<int, kMaxStateDim> rows{};  // the measured components
  int k = 0;
  for (int c = 0; c < n; ++c)
    if (m.measures(c)) rows[static_cast<std::size_t>(k++)] = c;
  Cov K = Cov::Zero(n, n);
  if (k == 0) return K;
  Cov PHt(n, k), S(k, k);  // P H^T and H P H^T + R
  for (int a = 0; a < k; ++a) {
    const int ra = rows[static_cast<std::size_t>(a)];
    PHt.col(a) = P.col(ra);
    for (int b = 0; b < k; ++b) S(a, b) = P(ra, rows[static_cast<std::size_t>(b)]);
    const double s = m.sigma[static_cast<std::size_t>(ra)];
    S(a, a) += s * s;
  }
  const Eigen::LLT<Cov> llt(S);
  const Cov gain = llt.solve(PHt.transpose()).transpose();  // P H^T S^-1, n x k
  for (int a = 0; a < k; ++a) K.col(rows[static_cast<std::size_t>(a)]) = gain.col(a);
  const Cov P_next = P - gain * PHt.transpose();
  P = 0.5 * (P_next + P_next.transpose());
  return K;
}

Cov steady_state_covariance(const Cov& F, const Cov& Qd, const MeasurementModel& m) {
  if (m.period_steps < 1) throw std::invalid_argument("steady_state_covariance: steps must be >= 1");
  Cov P = Cov::Zero(F.rows(), F.cols());
  // The iteration converges geometrically; when rounding noise (huge noise against small
  // measurement noise) keeps the change above the threshold, it stops once the change has not
  // decreased for kStall iterations instead of running all 200000.
  constexpr int kStall = 1000;
  double best = std::numeric_limits<double>::infinity();
  int since_best = 0;
  for (int it = 0; it < 200000; ++it) {
    Cov next = riccati_period(P, F, Qd, m);
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (!P.allFinite()) break;  // diverged: the caller refuses it
    if (change <= 1e-15 * (1.0 + P.cwiseAbs().maxCoeff())) break;
    if (change < best) {
      best = change;
      since_best = 0;
    } else if (++since_best >= kStall) {
      break;
    }
  }
  return P;
}

Cov steady_state_covariance(const Cov& F, const Cov& Qd, double sigma, int steps) {
  return steady_state_covariance(F, Qd, full_measurement(static_cast<int>(F.rows()), sigma, steps));
}

Cov riccati_change(const Cov& P, const Cov& F, const Cov& Qd, const MeasurementModel& m) {
  return riccati_period(P, F, Qd, m) - P;
}

double riccati_residual(const Cov& P, const Cov& F, const Cov& Qd, const MeasurementModel& m) {
  return riccati_change(P, F, Qd, m).cwiseAbs().maxCoeff();
}

double riccati_residual(const Cov& P, const Cov& F, const Cov& Qd, double sigma, int steps) {
  return riccati_residual(P, F, Qd, full_measurement(static_cast<int>(F.rows()), sigma, steps));
}

}  // namespace tradeoff
