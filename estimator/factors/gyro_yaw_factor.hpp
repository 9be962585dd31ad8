#pragma once
// 4-DoF rotation constraint: the yaw change between states i and j against the gyro's. With roll and pitch
// held (R_i = R_z(yaw_i) R_rp,i), the gyro predicts R_j = R_i Delta R~_ij, whose yaw is
// yaw_i + yaw(R_rp,i Delta R~_ij); so the residual is linear,
//
//   r = (yaw_j - yaw_i - Delta yaw~_ij) / sigma,   Delta yaw~_ij = yaw(R_rp,i Delta R~_ij),
//
// with sigma^2 the preintegrated rotation variance about the world's vertical. Yaw states are kept unwrapped
// (each new one starts at yaw_i + Delta yaw~_ij), so no angle wrapping is needed here.
#include <ceres/autodiff_cost_function.h>

namespace coral::estimator {

struct GyroYawFactor {
  GyroYawFactor(double delta_yaw, double sigma) : delta_yaw(delta_yaw), inverse_sigma(1.0 / sigma) {}

  template <typename T>
  bool operator()(const T* yaw_i, const T* yaw_j, T* residual) const {
    residual[0] = (yaw_j[0] - yaw_i[0] - delta_yaw) * inverse_sigma;
    return true;
  }

  static ceres::CostFunction* Create(double delta_yaw, double sigma) {
    return new ceres::AutoDiffCostFunction<GyroYawFactor, 1, 1, 1>(new GyroYawFactor(delta_yaw, sigma));
  }

  double delta_yaw, inverse_sigma;
};

}  // namespace coral::estimator
