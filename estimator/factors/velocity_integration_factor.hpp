#pragma once
// The position half of the radar velocity factor (paper eq. (1), and eq. (5) for 4-DoF): the position
// change between states i and j against the body velocity integrated with the gyro's rotation,
//
//   r_dp = L ( R_i^T (p_j - p_i) - (A_ij v_i + B_ij v_j) ),
//
// with v the states' body-frame velocities, linearly interpolated over [t_i, t_j] and rotated into frame i by
// the preintegrated gyro (A_ij, B_ij: GyroPreintegration::interpolationWeights), and L the square-root
// information of the interpolation error (a trotting body's velocity ripples about the straight line).
// Where ours differs from the paper's: its eq. (1) integrates the radar measurements themselves and carries
// a "- v_i dt" term from the IMU factor it was adapted from; we integrate the velocity *states* and let the
// radar measure them (RadarVelocityFactor, eq. (2)). The two agree when every frame has a radar estimate;
// ours keeps the positions constrained through frames with none (dropout, occlusion) and lets the leg
// factor and the radar share one velocity.
#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/state_rotation.hpp"

namespace coral::estimator {

template <typename Rotation>
struct VelocityIntegrationFactor {
  VelocityIntegrationFactor(Rotation rotation_i, const Eigen::Matrix3d& A, const Eigen::Matrix3d& B,
                            const Eigen::Matrix3d& sqrt_information)
      : rotation_i(rotation_i), A(A), B(B), L(sqrt_information) {}

  template <typename T>
  bool operator()(const T* p_i, const T* rot_i, const T* v_i, const T* p_j, const T* v_j, T* residual) const {
    const Eigen::Map<const Vector3<T>> pi(p_i), pj(p_j), vi(v_i), vj(v_j);
    const Matrix3<T> R_i = rotation_i(rot_i);
    Eigen::Map<Vector3<T>> r(residual);
    r = L.cast<T>() * (R_i.transpose() * (pj - pi) - A.cast<T>() * vi - B.cast<T>() * vj);
    return true;
  }

  static ceres::CostFunction* Create(Rotation rotation_i, const Eigen::Matrix3d& A, const Eigen::Matrix3d& B,
                                     const Eigen::Matrix3d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<VelocityIntegrationFactor, 3, 3, Rotation::kSize, 3, 3, 3>(
        new VelocityIntegrationFactor(rotation_i, A, B, sqrt_information));
  }

  Rotation rotation_i;
  Eigen::Matrix3d A, B, L;
};

using VelocityIntegrationFactor4Dof = VelocityIntegrationFactor<YawRotation>;
using VelocityIntegrationFactor6Dof = VelocityIntegrationFactor<QuaternionRotation>;

}  // namespace coral::estimator
