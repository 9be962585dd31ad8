#pragma once
// The velocity half of the radar velocity factor (paper eq. (2)): the body velocity the radar measured at
// state j (ego-velocity through the extrinsic and the gyro's lever arm), with its slowly varying bias,
//
//   r_v = L ( v_j - (v~_j - b^r_j) ),
//
// L the square-root information of the RANSAC's covariance. It holds no rotation, so it is the same for the
// 4-DoF and 6-DoF graphs. The paper's first-order bias correction is exact: the residual is linear in b^r.
#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/state_rotation.hpp"

namespace coral::estimator {

struct RadarVelocityFactor {
  RadarVelocityFactor(const Eigen::Vector3d& measured_v_B, const Eigen::Matrix3d& sqrt_information)
      : measured(measured_v_B), L(sqrt_information) {}

  template <typename T>
  bool operator()(const T* v_j, const T* b_j, T* residual) const {
    const Eigen::Map<const Vector3<T>> v(v_j), b(b_j);
    Eigen::Map<Vector3<T>> r(residual);
    r = L.cast<T>() * (v - (measured.cast<T>() - b));
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& measured_v_B, const Eigen::Matrix3d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<RadarVelocityFactor, 3, 3, 3>(
        new RadarVelocityFactor(measured_v_B, sqrt_information));
  }

  Eigen::Vector3d measured;
  Eigen::Matrix3d L;
};

}  // namespace coral::estimator
