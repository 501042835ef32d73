#include "abstraction/robot_dynamics.h"

#include <stdexcept>

namespace tradeoff {

Eigen::Matrix2d lqr_gain(const Eigen::Matrix2d& F, const Eigen::Matrix2d& G, double q, double r) {
  const Eigen::Matrix2d Q = q * Eigen::Matrix2d::Identity(), R = r * Eigen::Matrix2d::Identity();
  Eigen::Matrix2d S = Q;
  for (int it = 0; it < 1000000; ++it) {
    const Eigen::Matrix2d K = (R + G.transpose() * S * G).ldlt().solve(G.transpose() * S * F);
    const Eigen::Matrix2d S_next = Q + F.transpose() * S * (F - G * K);
    const double change = (S_next - S).cwiseAbs().maxCoeff();
    S = 0.5 * (S_next + S_next.transpose());
    if (change < 1e-13 * (1.0 + S.cwiseAbs().maxCoeff())) break;
  }
  return (R + G.transpose() * S * G).ldlt().solve(G.transpose() * S * F);
}

RobotDynamics::RobotDynamics(const Scenario& sc)
    : model_(sc.model),
      dim_(sc.state_dim()),
      dt_(sc.dt_s),
      sigma_w_(sc.sigma_w),
      k1_(sc.controller.k1),
      k2_(sc.controller.k2),
      k3_(sc.controller.k3),
      k4_(sc.controller.k4),
      v_min_(sc.controller.v_min_mps),
      v_max_(sc.rover.max_speed_mps),
      w_max_(sc.rover.max_turn_rate_radps),
      a_max_(sc.rover.max_accel_mps2) {
  // The hardware case of the paper: x1' = -0.3 x1 + 0.1 x2 + u1, x2' = 0.1 x1 - 0.3 x2 + u2.
  a_ << -0.3, 0.1, 0.1, -0.3;
  const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + dt_ * a_;
  const Eigen::Matrix2d G = dt_ * Eigen::Matrix2d::Identity();
  k_lqr_ = model_ == RobotModel::linear2d
               ? lqr_gain(F, G, sc.controller.lqr_q * dt_, sc.controller.lqr_r * dt_)
               : Eigen::Matrix2d::Zero();
}

Cov RobotDynamics::transition_jacobian(const double* x) const {
  Cov F = Cov::Identity(dim_, dim_);
  if (model_ == RobotModel::linear2d) {
    F.topLeftCorner(2, 2) += dt_ * a_;
    return F;
  }
  const double v = x[2], c = std::cos(x[3]), s = std::sin(x[3]);
  F(0, 2) = c * dt_;
  F(0, 3) = -v * s * dt_;
  F(1, 2) = s * dt_;
  F(1, 3) = v * c * dt_;
  return F;
}

Cov RobotDynamics::process_covariance() const {
  return Cov::Identity(dim_, dim_) * (sigma_w_ * sigma_w_ * dt_);
}

}  // namespace tradeoff
