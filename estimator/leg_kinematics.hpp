#pragma once
// Leg forward kinematics read from the robot's URDF (urdfdom): for each leg, the pose of the foot link in
// the body frame and its Jacobians at the measured joint angles (paper Sec. IV-A, eq. (10)-(11): the
// forward kinematic functions f_R, f_p and their derivatives J_R, J_p).
//
// Robot-agnostic: nothing about the geometry is hard-coded. The feet are the URDF links whose names end in
// `_foot` (exactly one per leg); the chain from the body link down to each foot is read from the URDF
// (joint origins, axes and types; fixed joints fold into the origins). Each leg's chain must hold exactly
// that leg's three joints of msg::kJointNames (FL_hip_x, FL_hip_y, FL_knee, ...), in any order. The foot
// sphere radius comes from the foot link's collision sphere, or, if the foot link has no collision, from
// a sphere on a link it is rigidly fixed to; either way the sphere's centre must be the foot link's origin
// (what the simulator reports as the foot position).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "messages/messages.hpp"

namespace coral::estimator {

// One leg at joint angles q. Columns of the Jacobians are the leg's joints in msg::kJointNames order
// (hip_x, hip_y, knee), so p_B_dot = J_p * qdot and omega_BF_B = J_w * qdot, with qdot those joints' rates.
struct FootKinematics {
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();    // m, foot (sphere) centre in the body frame: f_p(q)
  Eigen::Matrix3d R_BF = Eigen::Matrix3d::Identity();  // foot link orientation in the body frame: f_R(q)
  Eigen::Matrix3d J_p = Eigen::Matrix3d::Zero();    // m/rad: d p_B / d q
  Eigen::Matrix3d J_w = Eigen::Matrix3d::Zero();    // angular Jacobian, body frame (rad/s per rad/s)
};

class LegKinematics {
 public:
  // Reads `urdf_path`; throws msg::DatasetError naming the file (and the link or joint as the field) when
  // the file is unreadable or not a URDF, a link or joint is missing, or a chain is not as described above.
  explicit LegKinematics(const std::string& urdf_path, const std::string& body_link = "trunk");

  // `q` holds all twelve joint angles (rad) in msg::kJointNames order; only the leg's three are read.
  FootKinematics foot(int leg, const std::array<double, msg::kJoints>& q) const;
  double footRadius(int leg) const { return legs_[leg].radius; }  // m
  const std::string& footLink(int leg) const { return legs_[leg].foot_link; }

 private:
  struct ChainJoint {
    Eigen::Matrix3d R_prev_joint;  // joint frame in the previous joint's moving frame (or the body frame)
    Eigen::Vector3d t_prev_joint;
    Eigen::Vector3d axis;  // unit, joint frame
    bool prismatic = false;
    int column = 0;  // 0..2: the joint's place in the leg's kJointNames triple
  };
  struct Chain {
    std::vector<ChainJoint> joints;  // body to foot
    Eigen::Matrix3d R_last_foot = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t_last_foot = Eigen::Vector3d::Zero();
    double radius = 0.0;
    std::string foot_link;
  };
  std::array<Chain, msg::kLegs> legs_;
};

}  // namespace coral::estimator
