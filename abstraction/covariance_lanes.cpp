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
  float *p00, *p01, *p02, *p03, *p11, *p12, *p13, *p22, *p23, *p33;
};

}  // namespace

void predict_covariance_lanes(std::size_t n, const double* __restrict e2, const double* __restrict cos_e3,
                              const double* __restrict sin_e3, CovLanes p, const double* __restrict run,
                              double dt_s, double q_in) {
  const CovEntries P(p);
  const float dt = static_cast<float>(dt_s), q = static_cast<float>(q_in);
  // The entry pointers come from an array, where GCC does not trust __restrict: ivdep says the
  // lanes' arrays do not overlap.
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const float c = static_cast<float>(cos_e3[l]), s = static_cast<float>(sin_e3[l]);
    const float v = static_cast<float>(e2[l]), m = static_cast<float>(run[l]);
    // F rows 0 and 1: [1, 0, a, b] and [0, 1, f, g].
    const float a = c * dt, b = -v * s * dt, f = s * dt, g = v * c * dt;
    // Rows 0 and 1 of F P.
    const float r00 = P.p00[l] + a * P.p02[l] + b * P.p03[l];
    const float r01 = P.p01[l] + a * P.p12[l] + b * P.p13[l];
    const float r02 = P.p02[l] + a * P.p22[l] + b * P.p23[l];
    const float r03 = P.p03[l] + a * P.p23[l] + b * P.p33[l];
    const float r11 = P.p11[l] + f * P.p12[l] + g * P.p13[l];
    const float r12 = P.p12[l] + f * P.p22[l] + g * P.p23[l];
    const float r13 = P.p13[l] + f * P.p23[l] + g * P.p33[l];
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
                                     const double (&f)[2][2], double q_in) {
  const CovEntries P(p);
  const float a = static_cast<float>(f[0][0]), b = static_cast<float>(f[0][1]), c = static_cast<float>(f[1][0]),
              d = static_cast<float>(f[1][1]), q = static_cast<float>(q_in);
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const float m = static_cast<float>(run[l]);
    // F P, then (F P) F^T.
    const float r00 = a * P.p00[l] + b * P.p01[l], r01 = a * P.p01[l] + b * P.p11[l];
    const float r10 = c * P.p00[l] + d * P.p01[l], r11 = c * P.p01[l] + d * P.p11[l];
    const float n00 = r00 * a + r01 * b + q, n01 = r00 * c + r01 * d, n11 = r10 * c + r11 * d + q;
    P.p00[l] += m * (n00 - P.p00[l]);
    P.p01[l] += m * (n01 - P.p01[l]);
    P.p11[l] += m * (n11 - P.p11[l]);
  }
}

namespace {

// H = I, R = sigma^2 I: the original form, kept as it was (its results bit for bit, its speed).
void update_full(std::size_t n, double* const* xh_in, const double* const* x_in, const float* const* z_in,
                 CovLanes p, const double* __restrict run, double sigma) {
  double* __restrict e0 = xh_in[0];
  double* __restrict e1 = xh_in[1];
  double* __restrict e2 = xh_in[2];
  double* __restrict e3 = xh_in[3];
  const double* __restrict x0 = x_in[0];
  const double* __restrict x1 = x_in[1];
  const double* __restrict x2 = x_in[2];
  const double* __restrict x3 = x_in[3];
  const float* __restrict z0 = z_in[0];
  const float* __restrict z1 = z_in[1];
  const float* __restrict z2 = z_in[2];
  const float* __restrict z3 = z_in[3];
  const CovEntries P(p);
  if (sigma == 0.0) {  // an exact measurement: the filter takes it as it is
#pragma GCC ivdep
    for (std::size_t l = 0; l < n; ++l) {
      const double m = run[l];
      e0[l] += m * (x0[l] - e0[l]);
      e1[l] += m * (x1[l] - e1[l]);
      e2[l] += m * (x2[l] - e2[l]);
      e3[l] += m * (x3[l] - e3[l]);
      const float keep = 1.0f - static_cast<float>(m);
      for (float* e : {P.p00, P.p01, P.p02, P.p03, P.p11, P.p12, P.p13, P.p22, P.p23, P.p33}) e[l] *= keep;
    }
    return;
  }
  const float r = static_cast<float>(sigma) * static_cast<float>(sigma);
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const float m = static_cast<float>(run[l]);
    const float a00 = P.p00[l], a01 = P.p01[l], a02 = P.p02[l], a03 = P.p03[l], a11 = P.p11[l], a12 = P.p12[l],
                a13 = P.p13[l], a22 = P.p22[l], a23 = P.p23[l], a33 = P.p33[l];
    // S = P + r I = L L^T.
    const float l00 = std::sqrt(a00 + r), i0 = 1.0f / l00;
    const float l10 = a01 * i0, l20 = a02 * i0, l30 = a03 * i0;
    const float l11 = std::sqrt(a11 + r - l10 * l10), i1 = 1.0f / l11;
    const float l21 = (a12 - l20 * l10) * i1, l31 = (a13 - l30 * l10) * i1;
    const float l22 = std::sqrt(a22 + r - l20 * l20 - l21 * l21), i2 = 1.0f / l22;
    const float l32 = (a23 - l30 * l20 - l31 * l21) * i2;
    const float l33 = std::sqrt(a33 + r - l30 * l30 - l31 * l31 - l32 * l32), i3 = 1.0f / l33;
    // y = S^-1 (z - x_hat); the correction is K (z - x_hat) = P y. The innovation is formed in
    // double (positions are metres, innovations millimetres), then carried in single precision.
    const float n0 = static_cast<float>(x0[l] + sigma * z0[l] - e0[l]);
    const float n1 = static_cast<float>(x1[l] + sigma * z1[l] - e1[l]);
    const float n2 = static_cast<float>(x2[l] + sigma * z2[l] - e2[l]);
    const float n3 = static_cast<float>(x3[l] + sigma * z3[l] - e3[l]);
    const float w0 = n0 * i0, w1 = (n1 - l10 * w0) * i1, w2 = (n2 - l20 * w0 - l21 * w1) * i2,
                w3 = (n3 - l30 * w0 - l31 * w1 - l32 * w2) * i3;
    const float y3 = w3 * i3, y2 = (w2 - l32 * y3) * i2, y1 = (w1 - l21 * y2 - l31 * y3) * i1,
                y0 = (w0 - l10 * y1 - l20 * y2 - l30 * y3) * i0;
    const double md = run[l];
    e0[l] += md * static_cast<double>(a00 * y0 + a01 * y1 + a02 * y2 + a03 * y3);
    e1[l] += md * static_cast<double>(a01 * y0 + a11 * y1 + a12 * y2 + a13 * y3);
    e2[l] += md * static_cast<double>(a02 * y0 + a12 * y1 + a22 * y2 + a23 * y3);
    e3[l] += md * static_cast<double>(a03 * y0 + a13 * y1 + a23 * y2 + a33 * y3);
    // W = L^-1 P, column by column; P+ = P - W^T W.
    auto column = [&](float c0, float c1, float c2, float c3, float& u0, float& u1, float& u2, float& u3) {
      u0 = c0 * i0;
      u1 = (c1 - l10 * u0) * i1;
      u2 = (c2 - l20 * u0 - l21 * u1) * i2;
      u3 = (c3 - l30 * u0 - l31 * u1 - l32 * u2) * i3;
    };
    float w00, w10, w20, w30, w01, w11, w21, w31, w02, w12, w22, w32, w03, w13, w23, w33;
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

// A partial H (or one sigma per component): the same Cholesky algebra with R = diag(r_k) and
// each inverse pivot multiplied by the component's mask m_k (1 measured, 0 not). An unmeasured
// component's pivot is sqrt(d_k + 1) (d_k >= 0 its Schur complement, so it is finite and
// positive) times a zero: its column of L, its w_k and y_k and its row of W vanish, which leaves
// the Cholesky factor of H P H^T + R on the measured components. Its innovation is formed
// (the noise is drawn anyway) and multiplied by zero.
void update_partial(std::size_t n, double* const* xh_in, const double* const* x_in, const float* const* z_in,
                    CovLanes p, const double* __restrict run, const MeasurementModel& model) {
  double* __restrict e0 = xh_in[0];
  double* __restrict e1 = xh_in[1];
  double* __restrict e2 = xh_in[2];
  double* __restrict e3 = xh_in[3];
  const double* __restrict x0 = x_in[0];
  const double* __restrict x1 = x_in[1];
  const double* __restrict x2 = x_in[2];
  const double* __restrict x3 = x_in[3];
  const float* __restrict z0 = z_in[0];
  const float* __restrict z1 = z_in[1];
  const float* __restrict z2 = z_in[2];
  const float* __restrict z3 = z_in[3];
  const CovEntries P(p);
  float mk[4], r[4];
  double s[4];
  for (int k = 0; k < 4; ++k) {
    const bool on = k < model.dim && model.measured[static_cast<std::size_t>(k)];
    mk[k] = on ? 1.0f : 0.0f;
    s[k] = on ? model.sigma[static_cast<std::size_t>(k)] : 0.0;
    const float sf = static_cast<float>(s[k]);
    r[k] = sf * sf + (1.0f - mk[k]);  // the unmeasured pivot's + 1
  }
  const float m0 = mk[0], m1 = mk[1], m2 = mk[2], m3 = mk[3], r0 = r[0], r1 = r[1], r2 = r[2], r3 = r[3];
  const double s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
#pragma GCC ivdep
  for (std::size_t l = 0; l < n; ++l) {
    const float m = static_cast<float>(run[l]);
    const float a00 = P.p00[l], a01 = P.p01[l], a02 = P.p02[l], a03 = P.p03[l], a11 = P.p11[l], a12 = P.p12[l],
                a13 = P.p13[l], a22 = P.p22[l], a23 = P.p23[l], a33 = P.p33[l];
    // S = P + R = L L^T on the measured components.
    const float l00 = std::sqrt(a00 + r0), i0 = m0 / l00;
    const float l10 = a01 * i0, l20 = a02 * i0, l30 = a03 * i0;
    const float l11 = std::sqrt(a11 + r1 - l10 * l10), i1 = m1 / l11;
    const float l21 = (a12 - l20 * l10) * i1, l31 = (a13 - l30 * l10) * i1;
    const float l22 = std::sqrt(a22 + r2 - l20 * l20 - l21 * l21), i2 = m2 / l22;
    const float l32 = (a23 - l30 * l20 - l31 * l21) * i2;
    const float l33 = std::sqrt(a33 + r3 - l30 * l30 - l31 * l31 - l32 * l32), i3 = m3 / l33;
    const float n0 = static_cast<float>(x0[l] + s0 * z0[l] - e0[l]);
    const float n1 = static_cast<float>(x1[l] + s1 * z1[l] - e1[l]);
    const float n2 = static_cast<float>(x2[l] + s2 * z2[l] - e2[l]);
    const float n3 = static_cast<float>(x3[l] + s3 * z3[l] - e3[l]);
    const float w0 = n0 * i0, w1 = (n1 - l10 * w0) * i1, w2 = (n2 - l20 * w0 - l21 * w1) * i2,
                w3 = (n3 - l30 * w0 - l31 * w1 - l32 * w2) * i3;
    const float y3 = w3 * i3, y2 = (w2 - l32 * y3) * i2, y1 = (w1 - l21 * y2 - l31 * y3) * i1,
                y0 = (w0 - l10 * y1 - l20 * y2 - l30 * y3) * i0;
    const double md = run[l];
    e0[l] += md * static_cast<double>(a00 * y0 + a01 * y1 + a02 * y2 + a03 * y3);
    e1[l] += md * static_cast<double>(a01 * y0 + a11 * y1 + a12 * y2 + a13 * y3);
    e2[l] += md * static_cast<double>(a02 * y0 + a12 * y1 + a22 * y2 + a23 * y3);
    e3[l] += md * static_cast<double>(a03 * y0 + a13 * y1 + a23 * y2 + a33 * y3);
    auto column = [&](float c0, float c1, float c2, float c3, float& u0, float& u1, float& u2, float& u3) {
      u0 = c0 * i0;
      u1 = (c1 - l10 * u0) * i1;
      u2 = (c2 - l20 * u0 - l21 * u1) * i2;
      u3 = (c3 - l30 * u0 - l31 * u1 - l32 * u2) * i3;
    };
    float w00, w10, w20, w30, w01, w11, w21, w31, w02, w12, w22, w32, w03, w13, w23, w33;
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

}  // namespace

void update_covariance_lanes(std::size_t n, double* const* xh, const double* const* x, const float* const* z,
                             CovLanes p, const double* run, const MeasurementModel& m) {
  // Written out, not m.is_full_uniform(): this file calls no inline function of another header
  // that could be left out of line (see law_kernel.cpp's top).
  bool full = m.dim > 0;
  for (int k = 0; k < m.dim; ++k)
    full = full && m.measured[static_cast<std::size_t>(k)] && m.sigma[static_cast<std::size_t>(k)] == m.sigma[0];
  if (full)
    update_full(n, xh, x, z, p, run, m.sigma[0]);
  else
    update_partial(n, xh, x, z, p, run, m);
}

namespace {

// trigger_lanes' pass over the lanes; kBlock: compare only the entries marked in `compared` (a
// loop of its own, so that the comparison of every entry stays as it was).
template <bool kBlock>
std::size_t trigger_pass(std::size_t n, const double* __restrict xh0, const double* __restrict xh1, CovLanes p,
                         const double* __restrict run, const double (&q)[kCovEntries],
                         const bool (&compared)[kCovEntries], double eps_var, double wx, double wy, double eps2,
                         unsigned char* __restrict stop) {
  std::size_t stopped = 0;
  for (std::size_t l = 0; l < n; ++l) {
    stop[l] = 0;
    if (run[l] == 0.0) continue;
    const double ex = xh0[l] - wx, ey = xh1[l] - wy;
    if (ex * ex + ey * ey >= eps2) continue;
    double dev = 0.0;
    for (int k = 0; k < kCovEntries; ++k)
      if (!kBlock || compared[k]) dev = std::max(dev, std::abs(static_cast<double>(p[k][l]) - q[k]));
    if (dev < eps_var) {
      stop[l] = 1;
      ++stopped;
    }
  }
  return stopped;
}

}  // namespace

std::size_t trigger_lanes(std::size_t n, const double* __restrict xh0, const double* __restrict xh1,
                          CovLanes p, const double* __restrict run, const Cov& q_target,
                          const MeasurementModel& loc, double eps_var, double wx, double wy, double eps2,
                          unsigned char* __restrict stop) {
  double q[kCovEntries];
  bool compared[kCovEntries];  // the measured block (every entry when loc measures everything)
  for (int r = 0; r < kMaxStateDim; ++r)
    for (int c = r; c < kMaxStateDim; ++c) {
      q[cov_entry(r, c)] = r < q_target.rows() && c < q_target.cols() ? q_target(r, c) : 0.0;
      const bool rm = r >= loc.dim || loc.measured[static_cast<std::size_t>(r)];
      const bool cm = c >= loc.dim || loc.measured[static_cast<std::size_t>(c)];
      compared[cov_entry(r, c)] = rm && cm;
    }
  bool every_entry = true;
  for (int k = 0; k < kCovEntries; ++k) every_entry = every_entry && compared[k];
  return every_entry ? trigger_pass<false>(n, xh0, xh1, p, run, q, compared, eps_var, wx, wy, eps2, stop)
                     : trigger_pass<true>(n, xh0, xh1, p, run, q, compared, eps_var, wx, wy, eps2, stop);
}

}  // namespace TRADEOFF_KERNEL_NS
}  // namespace tradeoff
