#include "eval/trajectory_alignment.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "eval/eval_error.hpp"

namespace coral::eval {

std::string_view alignmentName(Alignment alignment) {
  switch (alignment) {
    case Alignment::PosYaw: return "posyaw";
    case Alignment::Se3: return "se3";
    case Alignment::Sim3: return "sim3";
    case Alignment::None: return "none";
  }
  return "none";
}

Alignment parseAlignment(std::string_view name) {
  for (Alignment a : {Alignment::PosYaw, Alignment::Se3, Alignment::Sim3, Alignment::None})
    if (name == alignmentName(a)) return a;
  throw EvalError("unknown alignment '" + std::string(name) + "' (expected posyaw, se3, sim3 or none)");
}

msg::PoseStamped AlignmentTransform::apply(const msg::PoseStamped& est) const {
  msg::PoseStamped out = est;
  out.position = scale * (R * est.position) + t;
  out.orientation = Eigen::Quaterniond(R * est.orientation.normalized().toRotationMatrix());
  return out;
}

AlignmentTransform alignTrajectory(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                                   Alignment alignment) {
  AlignmentTransform T;
  if (alignment == Alignment::None) return T;
  const Eigen::Index n = static_cast<Eigen::Index>(est.size());
  Eigen::Matrix3Xd p_est(3, n), p_gt(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    p_est.col(k) = est[static_cast<std::size_t>(k)].position;
    p_gt.col(k) = gt[static_cast<std::size_t>(k)].position;
  }
  if (alignment == Alignment::PosYaw) {
    const Eigen::Vector3d mean_est = p_est.rowwise().mean();
    const Eigen::Vector3d mean_gt = p_gt.rowwise().mean();
    const Eigen::Matrix3d C = (p_est.colwise() - mean_est) * (p_gt.colwise() - mean_gt).transpose();
    const double yaw = std::atan2(C(0, 1) - C(1, 0), C(0, 0) + C(1, 1));
    T.R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.t = mean_gt - T.R * mean_est;
    return T;
  }
  if (alignment == Alignment::Sim3 && (p_est.colwise() - p_est.rowwise().mean()).squaredNorm() == 0.0)
    throw EvalError("sim3 alignment needs an estimate that moves (its positions are all equal)");
  const Eigen::Matrix4d S = Eigen::umeyama(p_est, p_gt, alignment == Alignment::Sim3);
  // umeyama returns [s R, t; 0, 1]; the columns of s R have norm s.
  T.scale = alignment == Alignment::Sim3 ? S.block<3, 1>(0, 0).norm() : 1.0;
  T.R = S.block<3, 3>(0, 0) / T.scale;
  T.t = S.block<3, 1>(0, 3);
  return T;
}

}  // namespace coral::eval
