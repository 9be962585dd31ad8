#pragma once
// Absolute trajectory error (ATE) of an aligned estimate, per associated pose k, after the toolbox:
//   translation  e_t,k = || p_gt,k - p_est,k ||                       (m)
//   rotation     e_r,k = angle of R_est,k R_gt,k^T                     (deg)
//   height       e_z,k = z_gt,k - z_est,k                              (m, signed; its RMSE is ATE_z)
// ATE_t, ATE_r and ATE_z are the RMSE of these over all associated poses.
#include <vector>

#include "eval/error_statistics.hpp"
#include "messages/messages.hpp"

namespace coral::eval {

struct AbsoluteErrors {
  std::vector<double> t;               // s, the estimate's stamps
  std::vector<double> translation;     // m
  std::vector<double> rotation_deg;    // deg
  std::vector<double> z;               // m, signed
  ErrorStatistics translation_stats;   // .rmse is ATE_t
  ErrorStatistics rotation_stats;      // .rmse is ATE_r
  ErrorStatistics z_stats;             // of |e_z|; .rmse is ATE_z
};

// est_aligned[k] (already aligned) belongs with gt[k].
AbsoluteErrors absoluteErrors(const std::vector<msg::PoseStamped>& est_aligned,
                              const std::vector<msg::PoseStamped>& gt);

// The rotation angle of q (rad, in [0, pi]), accurate near zero (unlike acos of the trace).
double rotationAngle(const Eigen::Quaterniond& q);

}  // namespace coral::eval
