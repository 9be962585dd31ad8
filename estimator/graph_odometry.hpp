#pragma once
// A dataset through the front-ends into the sliding-window graph: the `mono`, `radar`, `leg` and `coral`
// methods (estimator/odometry_methods.hpp). The streams are replayed in time order, as they would arrive
// on the robot: each IMU sample updates the attitude filter and the gyro the graph integrates; each joint
// sample with its contact state gives a leg velocity; each radar scan gives an ego-velocity (through the
// extrinsic and the gyro's lever arm) and a new state, solved at once. Everything starts at the IMU's first
// rest period (attitude and gyro bias); poses are the body's, one per radar frame, in the odometry frame
// (the first frame's position at the origin, yaw 0, roll and pitch from gravity).
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimator/odometry_methods.hpp"
#include "messages/dataset.hpp"

namespace coral::estimator {

struct GraphOdometryOptions {
  SlidingWindowOptions window;     // orientation, use_radar, use_leg are set from the method
  RadarEgoVelocityOptions radar;   // ransac is set from the method
};

struct GraphOdometryResult {
  std::vector<msg::PoseStamped> poses;
  SlidingWindowStats stats;
  std::map<std::string, long> radar_dropped;  // why scans gave no velocity, and how many
  std::map<std::string, long> leg_dropped;    // why joint samples gave no leg velocity
  std::vector<double> frame_seconds;          // wall time of each radar frame (ego-velocity + solve)
};

class GraphDivergence : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GraphDivergence on a non-finite pose, std::runtime_error when the dataset cannot start an estimate (no rest period, no radar frame after
// it) and msg::DatasetError for metadata it needs and lacks (the noise figures).
GraphOdometryResult runGraphOdometry(const msg::Dataset& dataset, const OdometryConfig& config,
                                     GraphOdometryOptions options = {});

}  // namespace coral::estimator
