#include "sensors/imu.hpp"

#include <cmath>
#include <stdexcept>


namespace coral::sensors {

Imu::Imu(const mjModel* model, ImuOptions options, std::uint64_t seed)
    : model_(model),
      options_(options),
      gyro_noise_(seed, "imu/gyro_noise"),
      accel_noise_(seed, "imu/accel_noise"),
      gyro_walk_(seed, "imu/gyro_bias"),
      accel_walk_(seed, "imu/accel_bias") {
  site_ = mj_name2id(model, mjOBJ_SITE, "imu");
  if (site_ < 0) throw std::runtime_error("robot model has no 'imu' site");
  gyro_bias_ = gaussian(gyro_walk_, options_.gyro_turn_on_bias);
  accel_bias_ = gaussian(accel_walk_, options_.accel_turn_on_bias);
}

Eigen::Vector3d Imu::gaussian(NoiseStream& stream, double sigma) {
  const double x = stream.gaussian(sigma), y = stream.gaussian(sigma), z = stream.gaussian(sigma);
  return {x, y, z};
}

void Imu::addBiasStep(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  gyro_bias_ += gyro;
  accel_bias_ += accel;
}

msg::ImuSample Imu::sample(mjData* data, double t) {
  mj_rnePostConstraint(model_, data);
  mjtNum acc[6], vel[6];  // [angular; linear], site frame
  mj_objectAcceleration(model_, data, mjOBJ_SITE, site_, acc, /*flg_local=*/1);  // includes -gravity
  mj_objectVelocity(model_, data, mjOBJ_SITE, site_, vel, /*flg_local=*/1);
  // Discrete white noise of a density q sampled at rate f has sigma = q sqrt(f); a random walk of
  // density q moves by q sqrt(dt) per sample.
  const double dt = 1.0 / options_.rate;
  gyro_bias_ += gaussian(gyro_walk_, options_.gyro_bias_random_walk * std::sqrt(dt));
  accel_bias_ += gaussian(accel_walk_, options_.accel_bias_random_walk * std::sqrt(dt));
  msg::ImuSample s;
  s.t = t;
  s.gyro = Eigen::Vector3d(vel[0], vel[1], vel[2]) + gyro_bias_ +
           gaussian(gyro_noise_, options_.gyro_noise_density * std::sqrt(options_.rate));
  s.accel = Eigen::Vector3d(acc[3], acc[4], acc[5]) + accel_bias_ +
            gaussian(accel_noise_, options_.accel_noise_density * std::sqrt(options_.rate));
  return s;
}

}  // namespace coral::sensors
