#include "sim/terrain_probe.hpp"

#include "sim/geom_groups.hpp"

namespace coral::sim {

double TerrainProbe::height(double x, double y, double from_z, double fallback) const {
  const mjtNum start[3] = {x, y, from_z};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  mjtByte groups[mjNGROUP] = {0};
  groups[kTerrainGroup] = 1;
  int geom = -1;
  const mjtNum dist = mj_ray(model_, data_, start, down, groups, /*flg_static=*/1, /*bodyexclude=*/-1, &geom);
  return dist < 0.0 ? fallback : from_z - dist;
}

}  // namespace coral::sim
