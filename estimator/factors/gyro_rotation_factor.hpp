#pragma once
// 6-DoF rotation constraint (Park et al. 2021: the gyro preintegration that holds the full rotation):
//
//   r = L Log( Delta R~_ij^T R_i^T R_j ),
//
// L the square-root information of the preintegrated rotation covariance (GyroPreintegration).
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>

namespace coral::estimator {

struct GyroRotationFactor {
  GyroRotationFactor(const Eigen::Matrix3d& delta_R, const Eigen::Matrix3d& sqrt_information)
      : delta_q_inverse(Eigen::Quaterniond(delta_R).conjugate()), L(sqrt_information) {}

  template <typename T>
  bool operator()(const T* q_i, const T* q_j, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> qi(q_i), qj(q_j);
    const Eigen::Quaternion<T> error = delta_q_inverse.cast<T>() * qi.conjugate() * qj;
    const T wxyz[4] = {error.w(), error.x(), error.y(), error.z()};
    T phi[3];
    ceres::QuaternionToAngleAxis(wxyz, phi);  // takes the shorter way round (w >= 0)
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = L.cast<T>() * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(phi);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Matrix3d& delta_R, const Eigen::Matrix3d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<GyroRotationFactor, 3, 4, 4>(new GyroRotationFactor(delta_R, sqrt_information));
  }

  Eigen::Quaterniond delta_q_inverse;
  Eigen::Matrix3d L;
};

}  // namespace coral::estimator
