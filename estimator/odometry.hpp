#pragma once
// Every method of odometry_methods.hpp run over a dataset through one call, so `coral estimate`,
// `coral run` and the tests treat EKF-RIO and the graph methods alike.
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "estimator/odometry_methods.hpp"
#include "messages/dataset.hpp"

namespace coral::estimator {

struct OdometryRun {
  std::string variant;                         // variantName(config): the trajectory's file name
  std::vector<msg::PoseStamped> poses;         // body poses in the odometry frame, one per radar frame
  std::vector<std::pair<std::string, long>> counts;  // what happened, e.g. {"radar updates accepted", 512}
  std::map<std::string, long> dropped;         // why measurements were dropped ("radar: too few inliers" -> n)
  std::vector<double> frame_seconds;           // wall time per radar frame (graph methods)
  double seconds = 0.0;                        // wall time of the whole run

  // The given quantile (0.5: median) of the per-frame wall time, ms; 0 when no frame was timed.
  double frameMilliseconds(double quantile) const;
};

// The estimate stopped being finite: the method failed on this data (not bad input).
class OdometryDivergence : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws msg::DatasetError (metadata the method needs), OdometryDivergence, std::runtime_error (no rest
// period to start from, no radar frame after it).
OdometryRun runOdometry(const msg::Dataset& dataset, const OdometryConfig& config);

}  // namespace coral::estimator
