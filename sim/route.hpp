#pragma once
// The route a scenario describes: a chain of segments swept into a centre line.
// Arc length s runs from 0 at the start to length() at the end. Heights are those of the walking
// surface on the centre line (stairs: the tread under s). Headings are yaw about world z (rad),
// 0 along world +x, counter-clockwise positive (REP-103).
#include <Eigen/Core>
#include <vector>

#include "sim/scenario.hpp"

namespace coral::sim {

struct RoutePoint {
  Eigen::Vector3d position;  // world, on the walking surface
  double heading = 0.0;      // rad
  double grade = 0.0;        // rad, rise of the surface along the heading (stairs: mean flight slope)
  double speed = 0.0;        // commanded walking speed here (m/s)
  int segment = 0;           // index into Scenario::route.segments
};

struct RouteProjection {
  double s = 0.0;        // arc length of the closest centre-line point
  double lateral = 0.0;  // signed offset from the centre line, + to the left of the heading (m)
};

class Route {
 public:
  explicit Route(const Scenario& scenario);

  double length() const;
  RoutePoint at(double s) const;  // s is clamped to [0, length()]
  // Closest centre-line point to xy, searched only within [s_hint - window, s_hint + window] so that a
  // loop that passes the same place twice resolves to the pass the robot is on.
  RouteProjection project(const Eigen::Vector2d& xy, double s_hint, double window = 3.0) const;
  // World point at arc length s, lateral offset (+ left) and height above the centre-line surface.
  Eigen::Vector3d toWorld(double s, double offset, double height = 0.0) const;

 private:
  // implementation-defined (dense samples of the centre line, per-segment start poses, ...)
  struct Sample {
    double s;
    Eigen::Vector3d p;
    double heading, grade, speed;
    int segment;
  };
  std::vector<Sample> samples_;
  double length_ = 0.0;

  // Start pose of every segment (the route starts at the world origin heading along +x) and the
  // segment itself: at() evaluates the segment's geometry exactly (stairs are true step functions).
  struct Piece {
    Segment segment;
    Eigen::Vector3d p0;  // centre-line surface point where the segment starts (height before a riser)
    double h0 = 0.0;     // heading at the start
  };
  std::vector<Piece> pieces_;
  int pieceAt(double s) const;                                 // index of the segment holding s
  RoutePoint evaluate(int piece, double u) const;              // u: arc length from the segment start
  double curvature(double s) const;                            // 1/m, + turning left
};

}  // namespace coral::sim
