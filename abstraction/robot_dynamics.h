// RobotDynamics: the continuous models of DESIGN.md, their feedback controllers and the
// Euler-Maruyama step, for the unicycle (eq. (unicycle) with the DFL law of eq. (controller)),
// the rover (the unicycle with speed, turn-rate and acceleration limits) and the linear 2-D
// system with an LQR waypoint regulator. Scalar inline functions on raw arrays, so the particle
// kernel and the single-robot validation share one implementation.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "abstraction/scenario.h"

namespace tradeoff {

constexpr int kMaxStateDim = 4;

// cos and sin of x. The sine is a shifted cosine: GCC fuses sin+cos of one argument into a
// sincos call that has no vector version, which would keep the particle loops scalar.
inline void cos_sin(double x, double& c, double& s) {
  c = std::cos(x);
  s = std::cos(x - 1.5707963267948966192313216916398);
}
using Cov = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStateDim, kMaxStateDim>;

class RobotDynamics {
 public:
  explicit RobotDynamics(const Scenario& scenario);

  int dim() const { return dim_; }
  double dt_s() const { return dt_; }
  RobotModel model() const { return model_; }

  // u = g_i(x_hat): drives the position toward the waypoint (wx, wy).
  void control(const double* xh, double wx, double wy, double* u) const {
    switch (model_) {
      case RobotModel::unicycle: return control_t<RobotModel::unicycle>(xh, wx, wy, u);
      case RobotModel::linear2d: return control_t<RobotModel::linear2d>(xh, wx, wy, u);
      case RobotModel::rover: return control_t<RobotModel::rover>(xh, wx, wy, u);
    }
  }

  // x <- x + f(x, u) dt + noise_scale * xi (xi standard normal; noise_scale = sigma_w sqrt(dt)
  // for the true state, 0 for the estimate's prediction).
  void step(double* x, const double* u, const double* xi, double noise_scale) const {
    switch (model_) {
      case RobotModel::unicycle: return step_t<RobotModel::unicycle>(x, u, xi, noise_scale);
      case RobotModel::linear2d: return step_t<RobotModel::linear2d>(x, u, xi, noise_scale);
      case RobotModel::rover: return step_t<RobotModel::rover>(x, u, xi, noise_scale);
    }
  }
  void predict(double* x, const double* u) const {
    static const double zero[kMaxStateDim] = {0, 0, 0, 0};
    step(x, u, zero, 0.0);
  }

  // The same with the model fixed at compile time: branch-free, so particle loops vectorize.
  template <RobotModel M>
  void control_t(const double* xh, double wx, double wy, double* u) const {
    double c = 0.0, s = 0.0;
    if constexpr (M != RobotModel::linear2d) cos_sin(xh[3], c, s);
    control_cs<M>(xh, c, s, wx, wy, u);
  }

  // The same with cos and sin of the estimate's heading xh[3] given (ignored by linear2d): the
  // particle kernel takes them from one vector sincos shared with the covariance prediction.
  template <RobotModel M>
  void control_cs(const double* xh, double c, double s, double wx, double wy, double* u) const {
    if constexpr (M == RobotModel::linear2d) {
      // u = -K (x_hat - x~) - A x~, the feed-forward making x~ an equilibrium.
      const double e0 = xh[0] - wx, e1 = xh[1] - wy;
      u[0] = -(k_lqr_(0, 0) * e0 + k_lqr_(0, 1) * e1) - (a_(0, 0) * wx + a_(0, 1) * wy);
      u[1] = -(k_lqr_(1, 0) * e0 + k_lqr_(1, 1) * e1) - (a_(1, 0) * wx + a_(1, 1) * wy);
    } else {
      const double v = xh[2];
      // eq. (controller): DFL with an outer linear law, dividing by max(v, v_min).
      const double ub1 = k1_ * (wx - xh[0]) - k2_ * v * c;
      const double ub2 = k3_ * (wy - xh[1]) - k4_ * v * s;
      const double v_div = std::max(v, v_min_);
      u[0] = ub1 * c + ub2 * s;
      u[1] = (ub2 * c - ub1 * s) / v_div;
      if constexpr (M == RobotModel::rover) {
        u[0] = std::min(std::max(u[0], -a_max_), a_max_);
        u[1] = std::min(std::max(u[1], -w_max_), w_max_);
      }
    }
  }

  template <RobotModel M>
  void step_t(double* x, const double* u, const double* xi, double noise_scale) const {
    double c = 0.0, s = 0.0;
    if constexpr (M != RobotModel::linear2d) cos_sin(x[3], c, s);
    step_cs<M>(x, c, s, u, xi, noise_scale);
  }

  // The same with cos and sin of the heading x[3] given (ignored by linear2d).
  template <RobotModel M>
  void step_cs(double* x, double c, double s, const double* u, const double* xi, double noise_scale) const {
    if constexpr (M == RobotModel::linear2d) {
      const double f0 = a_(0, 0) * x[0] + a_(0, 1) * x[1] + u[0];
      const double f1 = a_(1, 0) * x[0] + a_(1, 1) * x[1] + u[1];
      x[0] += f0 * dt_ + noise_scale * xi[0];
      x[1] += f1 * dt_ + noise_scale * xi[1];
    } else {
      const double v = x[2];
      x[0] += v * c * dt_ + noise_scale * xi[0];
      x[1] += v * s * dt_ + noise_scale * xi[1];
      x[2] += u[0] * dt_ + noise_scale * xi[2];
      x[3] += u[1] * dt_ + noise_scale * xi[3];
      if constexpr (M == RobotModel::rover) x[2] = std::min(std::max(x[2], -v_max_), v_max_);
    }
  }

  // F = I + dt df/dx at x (the extended filter's linearization; constant for linear2d).
  Cov transition_jacobian(const double* x) const;
  // Process noise covariance of one step: sigma_w^2 dt I.
  Cov process_covariance() const;
  double process_noise_scale() const { return sigma_w_ * std::sqrt(dt_); }

 private:
  RobotModel model_;
  int dim_;
  double dt_, sigma_w_;
  double k1_, k2_, k3_, k4_, v_min_;
  double v_max_, w_max_, a_max_;
  Eigen::Matrix2d a_;      // linear2d drift
  Eigen::Matrix2d k_lqr_;  // linear2d feedback gain
};

// Discrete LQR gain for x+ = F x + G u with weights q I, r I (iterated Riccati recursion).
Eigen::Matrix2d lqr_gain(const Eigen::Matrix2d& F, const Eigen::Matrix2d& G, double q, double r);

}  // namespace tradeoff
