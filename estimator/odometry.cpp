#include "estimator/odometry.hpp"

#include <algorithm>
#include <chrono>

#include "estimator/ekf_rio.hpp"
#include "estimator/graph_odometry.hpp"

namespace coral::estimator {

double OdometryRun::frameMilliseconds(double quantile) const {
  if (frame_seconds.empty()) return 0.0;
  std::vector<double> sorted = frame_seconds;
  const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  return 1e3 * sorted[k];
}

OdometryRun runOdometry(const msg::Dataset& dataset, const OdometryConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  OdometryRun run;
  run.variant = variantName(config);
  if (config.method == "ekf-rio") {
    EkfRioOptions options;
    options.imu = imuNoiseFromMetadata(dataset.meta, dataset.directory);
    options.ego_velocity.ransac = config.ransac;
    EkfRioRun ekf;
    try {
      ekf = runEkfRio(dataset, options);
    } catch (const EkfDivergence& e) {
      throw OdometryDivergence(e.what());
    }
    run.poses = std::move(ekf.poses);
    run.counts = {{"radar scans", ekf.scans},
                  {"radar updates accepted", ekf.accepted},
                  {"radar zero-velocity updates", ekf.zero_velocity},
                  {"radar updates gated out", ekf.gated},
                  {"radar scans without an estimate", ekf.no_estimate},
                  {"radar scans before the rest period", ekf.before_start},
                  {"IMU samples ignored", ekf.ignored_imu}};
    for (const auto& [reason, n] : ekf.no_estimate_reasons) run.dropped["radar: " + reason] = n;
  } else {
    GraphOdometryResult graph;
    try {
      graph = runGraphOdometry(dataset, config);
    } catch (const GraphDivergence& e) {
      throw OdometryDivergence(e.what());
    }
    run.poses = std::move(graph.poses);
    const SlidingWindowStats& s = graph.stats;
    run.counts = {{"radar frames", s.frames},
                  {"radar velocity factors", s.radar_factors},
                  {"leg factors", s.leg_factors},
                  {"intervals without leg data", s.leg_gaps},
                  {"radar velocities rejected by the cross-check", s.radar_rejected},
                  {"leg factors rejected by the cross-check", s.leg_rejected},
                  {"solver iterations", s.solver_iterations},
                  {"solver failures", s.solver_failures}};
    for (const auto& [reason, n] : graph.radar_dropped) run.dropped["radar: " + reason] = n;
    for (const auto& [reason, n] : graph.leg_dropped) run.dropped["leg: " + reason] = n;
    run.frame_seconds = std::move(graph.frame_seconds);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace coral::estimator
