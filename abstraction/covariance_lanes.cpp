// Compiled with the particle kernel's flags, once per instruction set (see
// abstraction/CMakeLists.txt). Every lane's arithmetic is its own, so results do not depend on
// the lane layout. The 4x4 algebra is written out: with F = I + dt df/dx of the unicycle only
// rows 0 and 1 of F differ from I, and the Cholesky factor of P + sigma^2 I gives both the gain
// and the Joseph-free update P - (L^-1 P)^T (L^-1 P), which stays symmetric by construction.
#include "abstraction/covariance_lanes.h"

#include <algorithm>
#include <cmath>

namespace tradeoff {
namespace TRADEOFF_KERNEL_NS {
namespace {

constexpr int E00 = cov_entry(0, 0), E01 = cov_entry(0, 1), E02 = cov_entry(0, 2), E03 = cov_entry(0, 3),
              E11 = cov_entry(1, 1), E12 = cov_entry(1, 2), E13 = cov_entry(1, 3), E22 = cov_entry(2, 2),
              E23 = cov_entry(2, 3), E33 = cov_entry(3, 3);

// The ten entry arrays by name, so the algebra below reads like the matrices it stands for.
struct CovEntries {
  explicit CovEntries(CovLanes p)
      : p00(p[E00]), p01(p[E01]), p02(p[E02]), p03(p[E03]), p11(p[E11]), p12(p[E12]), p13(p[E13]),
        p22(p[E22]), p23(p[E23]), p33(p[E33]) {}
  double *p00, *p01, *p02, *p03, *p11, *p12, *p13, *p22, *p23, *p33;
};

}  // namespace

void predict_covariance_lanes(std::size_t n, const double* __restrict e2, const double* __restrict cos_e3,
                              const double* __restrict sin_e3, CovLanes p, const double* __restrict run,
                              double dt_s, double q) {
  const CovEntries P(p);
  // The entry pointers come from an array, where GCC does not trust __restrict: ivdep says the
  // lanes' arrays do not overlap.
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const double c = cos_e3[l], s = sin_e3[l], v = e2[l], m = run[l];
    // F rows 0 and 1: [1, 0, a, b] and [0, 1, f, g].
    const double a = c * dt_s, b = -v * s * dt_s, f = s * dt_s, g = v * c * dt_s;
    // Rows 0 and 1 of F P.
    const double r00 = P.p00[l] + a * P.p02[l] + b * P.p03[l];
    const double r01 = P.p01[l] + a * P.p12[l] + b * P.p13[l];
    const double r02 = P.p02[l] + a * P.p22[l] + b * P.p23[l];
    const double r03 = P.p03[l] + a * P.p23[l] + b * P.p33[l];
    const double r11 = P.p11[l] + f * P.p12[l] + g * P.p13[l];
    const double r12 = P.p12[l] + f * P.p22[l] + g * P.p23[l];
    const double r13 = P.p13[l] + f * P.p23[l] + g * P.p33[l];
    // (F P) F^T; rows and columns 2 and 3 keep P's entries.
    P.p00[l] += m * (r00 + a * r02 + b * r03 + q - P.p00[l]);
    P.p01[l] += m * (r01 + f * r02 + g * r03 - P.p01[l]);
    P.p02[l] += m * (r02 - P.p02[l]);
    P.p03[l] += m * (r03 - P.p03[l]);
    P.p11[l] += m * (r11 + f * r12 + g * r13 + q - P.p11[l]);
    P.p12[l] += m * (r12 - P.p12[l]);
    P.p13[l] += m * (r13 - P.p13[l]);
    P.p22[l] += m * q;
    P.p33[l] += m * q;
  }
}

void predict_covariance_lanes_linear(std::size_t n, CovLanes p, const double* __restrict run,
                                     const double (&f)[2][2], double q) {
  const CovEntries P(p);
  const double a = f[0][0], b = f[0][1], c = f[1][0], d = f[1][1];
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const double m = run[l];
    // F P, then (F P) F^T.
    const double r00 = a * P.p00[l] + b * P.p01[l], r01 = a * P.p01[l] + b * P.p11[l];
    const double r10 = c * P.p00[l] + d * P.p01[l], r11 = c * P.p01[l] + d * P.p11[l];
    const double n00 = r00 * a + r01 * b + q, n01 = r00 * c + r01 * d, n11 = r10 * c + r11 * d + q;
    P.p00[l] += m * (n00 - P.p00[l]);
    P.p01[l] += m * (n01 - P.p01[l]);
    P.p11[l] += m * (n11 - P.p11[l]);
  }
}

void update_covariance_lanes(std::size_t n, double* const* xh_in, const double* const* x_in,
                             const double* const* z_in, CovLanes p, const double* __restrict run,
                             double sigma) {
  double* __restrict e0 = xh_in[0];
  double* __restrict e1 = xh_in[1];
  double* __restrict e2 = xh_in[2];
  double* __restrict e3 = xh_in[3];
  const double* __restrict x0 = x_in[0];
  const double* __restrict x1 = x_in[1];
  const double* __restrict x2 = x_in[2];
  const double* __restrict x3 = x_in[3];
  const double* __restrict z0 = z_in[0];
  const double* __restrict z1 = z_in[1];
  const double* __restrict z2 = z_in[2];
  const double* __restrict z3 = z_in[3];
  const CovEntries P(p);
  if (sigma == 0.0) {  // an exact measurement: the filter takes it as it is
#pragma GCC ivdep
    for (std::size_t l = 0; l < n; ++l) {
      const double m = run[l];
      e0[l] += m * (x0[l] - e0[l]);
      e1[l] += m * (x1[l] - e1[l]);
      e2[l] += m * (x2[l] - e2[l]);
      e3[l] += m * (x3[l] - e3[l]);
      for (double* e : {P.p00, P.p01, P.p02, P.p03, P.p11, P.p12, P.p13, P.p22, P.p23, P.p33}) e[l] -= m * e[l];
    }
    return;
  }
  const double r = sigma * sigma;
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const double m = run[l];
    const double a00 = P.p00[l], a01 = P.p01[l], a02 = P.p02[l], a03 = P.p03[l], a11 = P.p11[l], a12 = P.p12[l],
                 a13 = P.p13[l], a22 = P.p22[l], a23 = P.p23[l], a33 = P.p33[l];
    // S = P + r I = L L^T.
    const double l00 = std::sqrt(a00 + r), i0 = 1.0 / l00;
    const double l10 = a01 * i0, l20 = a02 * i0, l30 = a03 * i0;
    const double l11 = std::sqrt(a11 + r - l10 * l10), i1 = 1.0 / l11;
    const double l21 = (a12 - l20 * l10) * i1, l31 = (a13 - l30 * l10) * i1;
    const double l22 = std::sqrt(a22 + r - l20 * l20 - l21 * l21), i2 = 1.0 / l22;
    const double l32 = (a23 - l30 * l20 - l31 * l21) * i2;
    const double l33 = std::sqrt(a33 + r - l30 * l30 - l31 * l31 - l32 * l32), i3 = 1.0 / l33;
    // y = S^-1 (z - x_hat); the correction is K (z - x_hat) = P y.
    const double n0 = x0[l] + sigma * z0[l] - e0[l], n1 = x1[l] + sigma * z1[l] - e1[l];
    const double n2 = x2[l] + sigma * z2[l] - e2[l], n3 = x3[l] + sigma * z3[l] - e3[l];
    const double w0 = n0 * i0, w1 = (n1 - l10 * w0) * i1, w2 = (n2 - l20 * w0 - l21 * w1) * i2,
                 w3 = (n3 - l30 * w0 - l31 * w1 - l32 * w2) * i3;
    const double y3 = w3 * i3, y2 = (w2 - l32 * y3) * i2, y1 = (w1 - l21 * y2 - l31 * y3) * i1,
                 y0 = (w0 - l10 * y1 - l20 * y2 - l30 * y3) * i0;
    e0[l] += m * (a00 * y0 + a01 * y1 + a02 * y2 + a03 * y3);
    e1[l] += m * (a01 * y0 + a11 * y1 + a12 * y2 + a13 * y3);
    e2[l] += m * (a02 * y0 + a12 * y1 + a22 * y2 + a23 * y3);
    e3[l] += m * (a03 * y0 + a13 * y1 + a23 * y2 + a33 * y3);
    // W = L^-1 P, column by column; P+ = P - W^T W.
    auto column = [&](double c0, double c1, double c2, double c3, double& u0, double& u1, double& u2,
                      double& u3) {
      u0 = c0 * i0;
      u1 = (c1 - l10 * u0) * i1;
      u2 = (c2 - l20 * u0 - l21 * u1) * i2;
      u3 = (c3 - l30 * u0 - l31 * u1 - l32 * u2) * i3;
    };
    double w00, w10, w20, w30, w01, w11, w21, w31, w02, w12, w22, w32, w03, w13, w23, w33;
    column(a00, a01, a02, a03, w00, w10, w20, w30);
    column(a01, a11, a12, a13, w01, w11, w21, w31);
    column(a02, a12, a22, a23, w02, w12, w22, w32);
    column(a03, a13, a23, a33, w03, w13, w23, w33);
    P.p00[l] -= m * (w00 * w00 + w10 * w10 + w20 * w20 + w30 * w30);
    P.p01[l] -= m * (w00 * w01 + w10 * w11 + w20 * w21 + w30 * w31);
    P.p02[l] -= m * (w00 * w02 + w10 * w12 + w20 * w22 + w30 * w32);
    P.p03[l] -= m * (w00 * w03 + w10 * w13 + w20 * w23 + w30 * w33);
    P.p11[l] -= m * (w01 * w01 + w11 * w11 + w21 * w21 + w31 * w31);
    P.p12[l] -= m * (w01 * w02 + w11 * w12 + w21 * w22 + w31 * w32);
    P.p13[l] -= m * (w01 * w03 + w11 * w13 + w21 * w23 + w31 * w33);
    P.p22[l] -= m * (w02 * w02 + w12 * w12 + w22 * w22 + w32 * w32);
    P.p23[l] -= m * (w02 * w03 + w12 * w13 + w22 * w23 + w32 * w33);
    P.p33[l] -= m * (w03 * w03 + w13 * w13 + w23 * w23 + w33 * w33);
  }
}

std::size_t trigger_lanes(std::size_t n, const double* __restrict xh0, const double* __restrict xh1,
                          CovLanes p, const double* __restrict run, const Cov& q_target, double eps_var,
                          double wx, double wy, double eps2, unsigned char* __restrict stop) {
  double q[kCovEntries];
  for (int r = 0; r < kMaxStateDim; ++r)
    for (int c = r; c < kMaxStateDim; ++c)
      q[cov_entry(r, c)] = r < q_target.rows() && c < q_target.cols() ? q_target(r, c) : 0.0;
  std::size_t stopped = 0;
  for (std::size_t l = 0; l < n; ++l) {
    stop[l] = 0;
    if (run[l] == 0.0) continue;
    const double ex = xh0[l] - wx, ey = xh1[l] - wy;
    if (ex * ex + ey * ey >= eps2) continue;
    double dev = 0.0;
    for (int k = 0; k < kCovEntries; ++k) dev = std::max(dev, std::abs(p[k][l] - q[k]));
    if (dev < eps_var) {
      stop[l] = 1;
      ++stopped;
    }
  }
  return stopped;
}

}  // namespace TRADEOFF_KERNEL_NS
}  // namespace tradeoff
