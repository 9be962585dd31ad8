#include "sim/terrain_probe.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "sim/geom_groups.hpp"

namespace coral::sim {

TerrainProbe::TerrainProbe(const mjModel* model, const mjData* data) : model_(model), data_(data) {
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_group[g] != kTerrainGroup || (model->geom_contype[g] == 0 && model->geom_conaffinity[g] == 0))
      continue;
    const bool unbounded = model->geom_type[g] == mjGEOM_PLANE || model->geom_rbound[g] <= 0.0;
    geoms_.push_back({g, data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1], unbounded ? -1.0 : model->geom_rbound[g]});
  }
}

double TerrainProbe::height(double x, double y, double from_z, double fallback) const {
  const mjtNum start[3] = {x, y, from_z};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  double nearest = -1.0;
  for (const Footprint& f : geoms_) {
    if (f.radius >= 0.0 && (f.x - x) * (f.x - x) + (f.y - y) * (f.y - y) > f.radius * f.radius) continue;
    const int g = f.geom;
    double dist;
    switch (model_->geom_type[g]) {
      case mjGEOM_HFIELD: dist = mj_rayHfield(model_, data_, g, start, down); break;
      case mjGEOM_MESH: dist = mj_rayMesh(model_, data_, g, start, down); break;
      default:
        dist = mju_rayGeom(data_->geom_xpos + 3 * g, data_->geom_xmat + 9 * g, model_->geom_size + 3 * g, start, down,
                           model_->geom_type[g]);
    }
    if (dist >= 0.0 && (nearest < 0.0 || dist < nearest)) nearest = dist;
  }
  return nearest < 0.0 ? fallback : from_z - nearest;
}

Eigen::Vector3d TerrainProbe::normal(double x, double y, double from_z, double spacing) const {
  const double centre = height(x, y, from_z, 0.0);
  auto slope = [&](double dx, double dy) {
    const double ahead = (height(x + dx, y + dy, from_z, centre) - centre) / spacing;
    const double behind = (centre - height(x - dx, y - dy, from_z, centre)) / spacing;
    if (ahead * behind <= 0.0) return 0.0;
    return std::abs(ahead) < std::abs(behind) ? ahead : behind;
  };
  return Eigen::Vector3d(-slope(spacing, 0.0), -slope(0.0, spacing), 1.0).normalized();
}

}  // namespace coral::sim
