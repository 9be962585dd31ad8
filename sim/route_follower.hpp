#pragma once
// Turns the route into trot commands: walk along the centre line at the segment's speed, steer back onto
// it (pure pursuit on a look-ahead point), hold the trunk at a fixed height over the surface and pitch it
// with the surface's slope, start gently and stop at the route's end.
// The route is the robot's path plan: its centre line in the plane and its speeds. The surface under that
// line is what the terrain probe (the robot's perception) measures, never the route's own heights, so a
// trail's bumps or a stair's nosing are seen as they are built.
#include <Eigen/Core>

#include <vector>

#include "sim/gait_controller.hpp"
#include "sim/route.hpp"
#include "sim/terrain_probe.hpp"

namespace coral::sim {

struct RouteFollowerOptions {
  double start_delay = 0.5;     // s standing before the first step
  double acceleration = 0.6;    // m/s^2, speed ramp at the start and the end
  double lookahead = 0.6;       // m, pure-pursuit distance along the centre line
  double trunk_height = 0.53;   // m, trunk centre over the surface when level (legs at about 0.49 m)
  // m, trunk raised by this on a 29 deg (stair) climb and lowered by it on a descent: footholds land ahead
  // of the hips, higher up a climb (legs fold) and lower down a descent (legs stretch).
  double slope_raise = 0.02;
  double hip_distance = 0.40;   // m, hips ahead of and behind the trunk centre (the robot's geometry)
  double stance_window = 0.15;  // m either side of a hip: where its feet stand during a stance
  double smoothing_time = 0.1;  // s, low-pass of the surface height and slope (stairs are steps)
  // m of arc length between the surface heights probed along the centre line: a tenth of the spacing at
  // which the gait controller looks for step edges, so the map puts them where they are built.
  double map_spacing = 0.001;
  double stop_tolerance = 0.05; // m from the end: stop walking
};

class RouteFollower {
 public:
  explicit RouteFollower(const Route& route, RouteFollowerOptions options = {});

  // Command for the trunk at position p with heading yaw at time t; dt is the time since the last call.
  // The probe measures the surface along the centre line ahead of and behind the trunk.
  GaitCommand command(double t, double dt, const Eigen::Vector3d& p, double yaw, const TerrainProbe& probe);

  double progress() const { return s_; }                 // arc length reached (m)
  double lateralError() const { return lateral_; }       // m, + left of the centre line
  double headingError() const { return heading_error_; } // rad, route heading minus trunk heading
  double commandedSpeed() const { return speed_; }       // m/s
  bool finished() const { return finished_; }            // the end is reached and the robot told to stop

 private:
  const Route& route_;
  RouteFollowerOptions options_;
  double s_ = 0.0, lateral_ = 0.0, heading_error_ = 0.0, speed_ = 0.0;
  double height_ = 0.0, slope_ = 0.0;  // smoothed surface height under the trunk and its slope
  // Surface height probed at every map_spacing of arc length, NaN until first needed. The terrain is
  // static, so each centre-line point is probed once, as a map built from perception would hold it
  // (18 rays a step, a height field's among them, cost a tenth of the physics).
  std::vector<double> surface_;
  double surface(double s, const TerrainProbe& probe, double trunk_z);
  bool initialised_ = false, finished_ = false;
};

}  // namespace coral::sim
