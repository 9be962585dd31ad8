#pragma once
// What each radar point of a run was, for drawing: the truth of the simulation (a moving actor, a wrong
// elevation) and the verdict of the decoupled RANSAC (estimator/radar_ego_velocity.hpp) on that scan.
#include <vector>

#include "estimator/radar_ego_velocity.hpp"
#include "render/run_recording.hpp"

namespace coral::render {

// One status per point, the first that applies: Dynamic (on an actor), ElevationOutlier (its elevation
// was measured wrong), Inlier (the RANSAC kept it), Outlier (the RANSAC rejected it).
enum class RadarPointStatus { Inlier, Outlier, Dynamic, ElevationOutlier };

struct RadarPointView {
  RadarPointStatus status = RadarPointStatus::Outlier;
  bool ransac_inlier = false;  // drawn as a sphere if kept, as a cube if rejected
};

// Per scan, per point. Without radar truth every point is Inlier or Outlier by the RANSAC alone.
std::vector<std::vector<RadarPointView>> classifyRadarPoints(const RunRecording& run,
                                                             const estimator::RadarEgoVelocityOptions& options = {});

}  // namespace coral::render
