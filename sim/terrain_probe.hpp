#pragma once
// Privileged terrain knowledge for the gait controller: the height of the walking surface under a
// point, by a vertical ray against the geoms the feet collide with (terrain group, contype or
// conaffinity set), so it is exactly what the feet will stand on (treads, ramps, height-field cells).
// The terrain is static: its geoms are listed once with their footprint, and a probe tests only those
// whose footprint covers the point (mj_ray would test every geom of the world, meshes included).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace coral::sim {

// m above the trunk where the walking code's probe rays start: over anything a leg can reach.
inline constexpr double kProbeStartAboveTrunk = 1.0;

class TerrainProbe {
 public:
  TerrainProbe(const mjModel* model, const mjData* data);
  // Surface height at (x, y); `from_z` must be above the surface (ceilings are not terrain, so any
  // height above the robot works). Returns `fallback` where the ray hits nothing.
  double height(double x, double y, double from_z, double fallback) const;
  // The surface's unit normal at (x, y), from heights `spacing` to either side along x and y. Each axis
  // takes the gentler of its two one-sided slopes, zero where they disagree in sign (a minmod limiter):
  // a slope or a trail's bump gives its tilt, while a tread whose edge or riser lies within `spacing`
  // stays level rather than reading the step as a 45-degree incline.
  Eigen::Vector3d normal(double x, double y, double from_z, double spacing) const;

 private:
  struct Footprint {
    int geom;
    double x, y, radius;  // bounding circle in the xy plane (radius < 0: unbounded, e.g. a plane)
  };
  const mjModel* model_;
  const mjData* data_;
  std::vector<Footprint> geoms_;
};

}  // namespace coral::sim
