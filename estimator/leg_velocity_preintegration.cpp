#include "estimator/leg_velocity_preintegration.hpp"

namespace coral::estimator {

void LegVelocityPreintegration::add(const Eigen::Matrix3d& R_ik, const Eigen::Vector3d& v_B,
                                    const Eigen::Matrix3d& covariance_v, double dt) {
  if (!(dt > 0.0)) return;
  delta_p_ += R_ik * v_B * dt;
  bias_jacobian_ -= R_ik * dt;
  covariance_ += R_ik * covariance_v * R_ik.transpose() * (dt * dt);
  duration_ += dt;
}

}  // namespace coral::estimator
