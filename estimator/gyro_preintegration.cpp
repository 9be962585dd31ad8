#include "estimator/gyro_preintegration.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace coral::estimator {

void GyroPreintegration::integrate(const Eigen::Vector3d& omega_B, double dt) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d phi = omega_B * dt;
  segments_.push_back({duration_, dt, delta_R_ * expSO3(0.5 * phi)});
  const Eigen::Matrix3d step = expSO3(phi);
  const Eigen::Matrix3d Jr = rightJacobianSO3(phi);
  // Discrete noise of the rate held over dt: variance sigma_g^2 / dt per axis, times dt^2 on the angle.
  const double angle_variance = noise_density_ * noise_density_ * dt;
  covariance_ = step.transpose() * covariance_ * step + angle_variance * Jr * Jr.transpose();
  delta_R_ = delta_R_ * step;
  duration_ += dt;
}

void GyroPreintegration::interpolationWeights(Eigen::Matrix3d& A, Eigen::Matrix3d& B) const {
  A.setZero();
  B.setZero();
  if (duration_ <= 0.0) return;
  for (const Segment& s : segments_) {
    const double fraction = (s.start + 0.5 * s.dt) / duration_;
    A += s.R_mid * ((1.0 - fraction) * s.dt);
    B += s.R_mid * (fraction * s.dt);
  }
}

}  // namespace coral::estimator
