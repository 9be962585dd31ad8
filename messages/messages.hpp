#pragma once
// The messages a real robot's drivers would publish, and all the estimator ever sees of the robot besides
// its URDF. Everything may include this header; it includes nothing of the project's.
//
// Conventions (one place for all of them):
//   - SI units; time t in seconds (double) since the start of the run, on one clock for every stream.
//   - Frames after ROS REP-103: x forward, y left, z up. "Body" B is the trunk frame (URDF link `trunk`);
//     the IMU frame I (link `imu`) and radar frame R (link `radar`) are fixed to it, their extrinsics are
//     in the dataset's metadata.
//   - Radar Doppler is the radial velocity of the target relative to the sensor, positive moving away: a
//     static target seen from a sensor moving with velocity v (along unit direction u to the target) has
//     Doppler -(v . u).
//   - Accelerometer: specific force in the IMU frame (at rest and level it reads +9.81 m/s^2 along z).
//     Gyro: angular rate of the IMU frame in the IMU frame (rad/s).
//   - Joint order: FL, FR, HL, HR legs, each hip_x (abduction), hip_y (flexion), knee: kJointNames.
//   - Quaternions: Eigen (w, x, y, z) in memory; TUM files write qx qy qz qw.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace coral::msg {

inline constexpr int kLegs = 4;
inline constexpr int kJoints = 12;
inline constexpr std::array<const char*, kLegs> kLegNames = {"FL", "FR", "HL", "HR"};
inline constexpr std::array<const char*, kJoints> kJointNames = {
    "FL_hip_x", "FL_hip_y", "FL_knee", "FR_hip_x", "FR_hip_y", "FR_knee",
    "HL_hip_x", "HL_hip_y", "HL_knee", "HR_hip_x", "HR_hip_y", "HR_knee"};

// One detection of a chip radar, in the radar frame.
struct RadarPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  double doppler = 0.0;                                // m/s, + moving away
  double intensity = 0.0;                              // SNR, dB
};

struct RadarScan {
  double t = 0.0;
  std::vector<RadarPoint> points;  // may be empty (nothing detected, or a dropout)
};

struct ImuSample {
  double t = 0.0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s, IMU frame
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // m/s^2 specific force, IMU frame
};

struct JointState {
  double t = 0.0;
  std::array<double, kJoints> position{};  // rad
  std::array<double, kJoints> velocity{};  // rad/s
  std::array<bool, kJoints> valid{};       // false where an encoder dropped out (its values are then NaN)
};

struct ContactState {
  double t = 0.0;
  std::array<bool, kLegs> contact{};  // foot on the ground
};

// A pose of the body in the world (ground truth or an estimate).
struct PoseStamped {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // R_WB
};

}  // namespace coral::msg
