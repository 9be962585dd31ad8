#pragma once
// Privileged terrain knowledge for the gait controller: the height of the walking surface under a
// point, read by a vertical ray cast against the terrain geoms (group 0) of the compiled world, so it is
// exactly what the feet will collide with (treads, ramps, height-field triangles).
#include <mujoco/mujoco.h>

namespace coral::sim {

class TerrainProbe {
 public:
  TerrainProbe(const mjModel* model, const mjData* data) : model_(model), data_(data) {}
  // Surface height at (x, y); `from_z` must be above the surface (ceilings are not terrain, so any
  // height above the robot works). Returns `fallback` where the ray hits nothing.
  double height(double x, double y, double from_z, double fallback) const;

 private:
  const mjModel* model_;
  const mjData* data_;
};

}  // namespace coral::sim
