#pragma once
// Estimates are odometry in their own frame (they start at the origin with yaw 0). To draw them against
// the ground truth they are aligned at their first pose: the position and yaw (rotation about world z) that
// take the estimate's first pose onto the ground truth at the same instant. Roll and pitch stay as they
// are, since gravity makes them observable to every method. Unlike the scoring's posyaw fit over the whole
// trajectory, this uses nothing from the future: what a viewer sees at time t is what the method knew.
#include <Eigen/Core>
#include <vector>

#include "messages/messages.hpp"

namespace coral::render {

// The pose at time t, linear in position and slerp in rotation between the poses around t; clamped to the
// first and last pose outside their span. `poses` sorted by t and not empty.
msg::PoseStamped poseAt(const std::vector<msg::PoseStamped>& poses, double t);

// `estimate` moved by the position-and-yaw transform that puts its first pose on ground_truth at that time.
std::vector<msg::PoseStamped> alignAtFirstPose(const std::vector<msg::PoseStamped>& estimate,
                                               const std::vector<msg::PoseStamped>& ground_truth);

// Distance travelled along a trajectory (m) at each of its poses, from 0 at the first.
std::vector<double> travelledDistance(const std::vector<msg::PoseStamped>& poses);

}  // namespace coral::render
