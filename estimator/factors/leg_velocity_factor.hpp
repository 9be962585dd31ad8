#pragma once
// Preintegrated leg velocity factor (paper eq. (24)): the position change between states i and j against
// the leg velocities integrated between them (LegVelocityPreintegration), with the leg bias of state i,
//
//   r_dp = L ( R_i^T (p_j - p_i) - (Delta p~_ij + J_b b^l_i) ).
//
// The paper writes r = p_j - p_i - Delta p~_ij with Delta p~ in the world; ours is the same residual expressed
// in frame i (Delta p~ rotated by R_i^T), which keeps Delta p~ a constant of the factor. Only translation, as in
// the paper, so the leg factor constrains yaw (and, in 6-DoF, roll and pitch) only through the position.
#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/state_rotation.hpp"

namespace coral::estimator {

template <typename Rotation>
struct LegVelocityFactor {
  LegVelocityFactor(Rotation rotation_i, const Eigen::Vector3d& delta_p, const Eigen::Matrix3d& bias_jacobian,
                    const Eigen::Matrix3d& sqrt_information)
      : rotation_i(rotation_i), delta_p(delta_p), J_b(bias_jacobian), L(sqrt_information) {}

  template <typename T>
  bool operator()(const T* p_i, const T* rot_i, const T* p_j, const T* b_i, T* residual) const {
    const Eigen::Map<const Vector3<T>> pi(p_i), pj(p_j), b(b_i);
    const Matrix3<T> R_i = rotation_i(rot_i);
    Eigen::Map<Vector3<T>> r(residual);
    r = L.cast<T>() * (R_i.transpose() * (pj - pi) - (delta_p.cast<T>() + J_b.cast<T>() * b));
    return true;
  }

  static ceres::CostFunction* Create(Rotation rotation_i, const Eigen::Vector3d& delta_p,
                                     const Eigen::Matrix3d& bias_jacobian, const Eigen::Matrix3d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<LegVelocityFactor, 3, 3, Rotation::kSize, 3, 3>(
        new LegVelocityFactor(rotation_i, delta_p, bias_jacobian, sqrt_information));
  }

  Rotation rotation_i;
  Eigen::Vector3d delta_p;
  Eigen::Matrix3d J_b, L;
};

using LegVelocityFactor4Dof = LegVelocityFactor<YawRotation>;
using LegVelocityFactor6Dof = LegVelocityFactor<QuaternionRotation>;

}  // namespace coral::estimator
