#pragma once
// Preintegrated leg velocity (paper §IV-B, eq. (19)-(23), after Wisth et al. 2022): the body velocities the
// legs measured between two states, rotated into the frame of state i by the gyro and summed,
//   Delta p~_ij(b^l) = sum_k Delta R_ik (v~_k - b^l) dt_k = Delta p~_ij(0) + J_b b^l,  J_b = -sum_k Delta R_ik dt_k,
//   Sigma_ij         = sum_k Delta R_ik Sigma_v,k Delta R_ik^T dt_k^2.
// The model is linear in the bias, so the paper's first-order bias correction (eq. (23)) is exact here.
// Each measurement is held from its own time until the next one arrives (causal), with its covariance
// inflated while it is held past the time it was meant for (see add()).
#include <Eigen/Core>

namespace coral::estimator {

class LegVelocityPreintegration {
 public:
  // Adds v_B (body frame, m/s) with covariance Sigma_v held over dt, rotated by R_ik (the gyro's Delta R at
  // the middle of the span).
  void add(const Eigen::Matrix3d& R_ik, const Eigen::Vector3d& v_B, const Eigen::Matrix3d& covariance_v, double dt);

  double duration() const { return duration_; }
  const Eigen::Vector3d& deltaP() const { return delta_p_; }          // Delta p~_ij(0), frame of state i
  const Eigen::Matrix3d& biasJacobian() const { return bias_jacobian_; }  // J_b
  const Eigen::Matrix3d& covariance() const { return covariance_; }

 private:
  double duration_ = 0.0;
  Eigen::Vector3d delta_p_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d bias_jacobian_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();
};

}  // namespace coral::estimator
