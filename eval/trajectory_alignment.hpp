#pragma once
// Alignment of an estimate's world frame to the ground truth's, over all associated poses, after the rpg
// trajectory evaluation toolbox: find s, R, t minimising sum_k || p_gt,k - (s R p_est,k + t) ||^2
// (Umeyama 1991) within the family the mode allows:
//   posyaw  R a rotation about z only, s = 1 (the default for odometry: roll and pitch are observable
//           from gravity, position and yaw are not). Closed form: with C = sum (p_est - mean_est)
//           (p_gt - mean_gt)^T, yaw = atan2(C01 - C10, C00 + C11) maximises trace(R_z(yaw) C).
//   se3     any rotation, s = 1          (Eigen::umeyama without scaling)
//   sim3    any rotation and a scale     (Eigen::umeyama with scaling; for monocular-like estimates)
//   none    identity
// An aligned pose is p = s R p_est + t, R_WB = R R_WB,est.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "messages/messages.hpp"

namespace coral::eval {

enum class Alignment { PosYaw, Se3, Sim3, None };

// "posyaw", "se3", "sim3", "none": the names every output carries and parseAlignment() reads.
std::string_view alignmentName(Alignment alignment);
// Throws EvalError naming the accepted values when `name` is none of them.
Alignment parseAlignment(std::string_view name);

// Maps the estimate's world into the ground truth's: p_gt ~ scale * R * p_est + t.
struct AlignmentTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double scale = 1.0;

  msg::PoseStamped apply(const msg::PoseStamped& est) const;
};

// est[k] and gt[k] are associated poses (same length, at least one pair). Throws EvalError for sim3 when
// the estimate's positions are all equal (no scale to find).
AlignmentTransform alignTrajectory(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                                   Alignment alignment);

}  // namespace coral::eval
