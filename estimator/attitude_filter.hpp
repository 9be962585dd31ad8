#pragma once
// Attitude from the IMU alone (paper Sec. III: roll and pitch from the IMU, which the 4-DoF graph holds
// fixed). Gyro integration carries the full rotation; the accelerometer pulls roll and pitch toward
// gravity, Mahony-style (Mahony, Hamel and Pflimlin 2008, the proportional term), with a gain that backs
// off while the specific force departs from g (a trotting trunk accelerates by several m/s^2 each step).
// Yaw is unobservable without a heading sensor: it starts at 0 and drifts with the gyro.
//
// Everything starts from a rest period (the simulator stands 0.5 s before walking; a real robot stands
// before it walks too): the mean specific force gives roll and pitch, the mean rate the gyro bias.
//
// Frames: the IMU measures in its frame I; the filter reports the body B (metadata T_BI):
// R_WB = R_WI R_BI^T and omega_B = R_BI omega_I.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "messages/dataset.hpp"
#include "messages/messages.hpp"

namespace coral::estimator {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2 (CGPM 1901; the simulator's gravity)

// A rest period is a stretch of IMU samples of at least min_duration whose spread per axis stays below
// the thresholds; it is grown sample by sample while each new sample stays within the thresholds of the
// window's mean (so the first push of walking ends it rather than bending its mean).
struct RestDetectionOptions {
  double min_duration = 0.2;  // s: 20 samples at 100 Hz, a mean rate good to ~2e-4 rad/s (assumed)
  // rad/s, per-axis standard deviation: six times the 3DM-GX5-25's white noise at 100 Hz
  // (0.005 deg/s/sqrt(Hz) * sqrt(100 Hz) = 8.7e-4 rad/s).
  double max_gyro_std = 0.005;
  // m/s^2, per-axis standard deviation: five times the 3DM-GX5-25's white noise at 100 Hz
  // (100 ug/sqrt(Hz) * sqrt(100 Hz) = 0.0098 m/s^2); a trunk settling on its legs moves more.
  double max_accel_std = 0.05;
};

struct RestPeriod {
  std::size_t begin = 0, end = 0;  // samples [begin, end) of the stream
  double t_begin = 0.0, t_end = 0.0;  // s, times of the first and last sample
  Eigen::Vector3d mean_gyro_I = Eigen::Vector3d::Zero();   // rad/s: the gyro bias at rest
  Eigen::Vector3d mean_accel_I = Eigen::Vector3d::Zero();  // m/s^2: gravity's specific force at rest
};

// The first rest period of the stream. Throws std::runtime_error, saying what it looked for, if none.
RestPeriod detectRest(const std::vector<msg::ImuSample>& imu, const RestDetectionOptions& options = {});

// The rotation R_WB with yaw 0 (ZYX Euler angles) whose roll and pitch put the specific force f_B measured
// at rest along the world's +z: roll = atan2(f_y, f_z), pitch = atan2(-f_x, sqrt(f_y^2 + f_z^2)).
Eigen::Quaterniond levelAttitude(const Eigen::Vector3d& f_B);

struct AttitudeFilterOptions {
  double gravity = kStandardGravity;  // m/s^2
  // rad/s per rad of tilt error: a 20 s time constant. The gyro (bias known from rest to ~1e-4 rad/s)
  // drifts a few hundredths of a degree in that time, while the trot's accelerations, averaged over
  // 20 s, leave far less tilt error than a faster filter would (assumed, checked on recorded runs).
  double gain = 0.05;
  // m/s^2: the gain falls linearly from full at |f| = g to zero at | |f| - g | = accel_band, so hard
  // footfalls and pushes do not tilt the estimate (assumed: about one tenth of g).
  double accel_band = 1.0;
  RestDetectionOptions rest;
};

// Feed the IMU samples in time order; the filter holds the attitude at the latest one.
class AttitudeFilter {
 public:
  // Starts at rest.t_begin: roll and pitch from the mean specific force, yaw 0, gyro bias the mean rate.
  AttitudeFilter(const RestPeriod& rest, const msg::Extrinsic& T_BI, AttitudeFilterOptions options = {});

  // Integrates from the previous sample to this one (the mean of the two rates, the Mahony correction from
  // this sample's specific force). Samples not after the current time are ignored (counted).
  void add(const msg::ImuSample& sample);

  double time() const { return t_; }
  Eigen::Quaterniond R_WB() const { return q_WI_ * q_BI_.conjugate(); }
  Eigen::Vector3d omega_B() const { return q_BI_ * omega_I_; }  // bias-corrected rate at the latest sample, rad/s
  const Eigen::Vector3d& gyroBias_I() const { return gyro_bias_I_; }
  long ignored() const { return ignored_; }

 private:
  AttitudeFilterOptions options_;
  Eigen::Quaterniond q_BI_;
  Eigen::Quaterniond q_WI_;
  Eigen::Vector3d gyro_bias_I_;
  Eigen::Vector3d omega_I_ = Eigen::Vector3d::Zero();  // bias-corrected, latest sample
  double t_;
  long ignored_ = 0;
};

// The filter run over a whole stream, queried at any time.
class AttitudeTrajectory {
 public:
  // Detects the rest period (throws if there is none) and filters every sample from its start on.
  AttitudeTrajectory(const std::vector<msg::ImuSample>& imu, const msg::Extrinsic& T_BI,
                     const AttitudeFilterOptions& options = {});

  // R_WB at time t, interpolated (slerp) between the samples around t; held at the first and last sample
  // outside the span [begin(), end()].
  Eigen::Quaterniond R_WB(double t) const;
  double begin() const { return t_.front(); }
  double end() const { return t_.back(); }
  const RestPeriod& rest() const { return rest_; }

 private:
  RestPeriod rest_;
  std::vector<double> t_;
  std::vector<Eigen::Quaterniond> q_WB_;
};

}  // namespace coral::estimator
