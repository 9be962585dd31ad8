#pragma once
// Privileged terrain knowledge for the gait controller: the height of the walking surface under a
// point, by a vertical ray against the geoms the feet collide with (terrain group, contype or
// conaffinity set), so it is exactly what the feet will stand on (treads, ramps, height-field cells).
// The terrain is static: its geoms are listed once with their footprint, and a probe tests only those
// whose footprint covers the point (mj_ray would test every geom of the world, meshes included).
#include <mujoco/mujoco.h>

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
