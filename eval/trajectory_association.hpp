#pragma once
// Time association of an estimate with its ground truth, after the rpg trajectory evaluation toolbox
// (Zhang and Scaramuzza, IROS 2018): each estimate pose is paired with the ground-truth pose of the
// closest stamp, if that stamp is within max_dt (|t_est - t_gt| < max_dt, strict as in the toolbox).
// Estimate poses without a partner are dropped and counted. The ground truth may be far denser than the
// estimate (1 kHz against 20 Hz); two estimate poses may share a ground-truth pose when the estimate is
// the denser one (the toolbox's TUM-style associate uses each stamp once; with a denser ground truth, the
// usual case, both rules pair the same poses).
#include <cstddef>
#include <vector>

#include "messages/messages.hpp"

namespace coral::eval {

struct AssociationOptions {
  double max_dt = 0.02;  // s, the toolbox's default max_difference
};

// Paired poses, in the estimate's time order: est[k] belongs with gt[k] (gt_index[k] in the ground truth).
struct AssociatedTrajectory {
  std::vector<msg::PoseStamped> est;
  std::vector<msg::PoseStamped> gt;
  std::vector<std::size_t> gt_index;
  std::size_t dropped = 0;  // estimate poses with no ground-truth stamp within max_dt
};

// Both inputs in strictly increasing time (as msg::readTum guarantees). O((n + m) log m).
AssociatedTrajectory associate(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                               const AssociationOptions& options = {});

}  // namespace coral::eval
