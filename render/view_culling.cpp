#include "render/view_culling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace coral::render {

namespace {

// The frustum's bounds are widened by this share of their span: MuJoCo derives the horizontal ones from the
// viewport's aspect itself, and a geom kept too many costs a draw, never a pixel.
constexpr double kFrustumMargin = 0.1;
// Most sphere positions tried along one light's sweep; a longer sweep keeps its geom.
constexpr int kMaxSweepSteps = 256;
// m, the shortest step between them (a small geom's steps are its radius, each sphere grown by half a step).
constexpr double kMinSweepStep = 0.5;

struct Plane {  // n . x + d >= 0 inside, |n| = 1
  Eigen::Vector3d n;
  double d = 0.0;
};

Eigen::Vector3d vec(const float v[3]) { return {v[0], v[1], v[2]}; }

// The view's five bounding planes (no far plane: MuJoCo puts it past the world), in world coordinates.
std::array<Plane, 5> frustum(const mjvGLCamera& cam, double aspect) {
  const Eigen::Vector3d p = vec(cam.pos), f = vec(cam.forward).normalized();
  const Eigen::Vector3d u = (vec(cam.up) - vec(cam.up).dot(f) * f).normalized();
  const Eigen::Vector3d r = f.cross(u);
  const double n = cam.frustum_near;
  const double half_h = 0.5 * (cam.frustum_top - cam.frustum_bottom);
  const double half_w = aspect * half_h;
  const double grow_w = kFrustumMargin * 2.0 * half_w, grow_h = kFrustumMargin * 2.0 * half_h;
  const double left = cam.frustum_center - half_w - grow_w, right = cam.frustum_center + half_w + grow_w;
  const double bottom = cam.frustum_bottom - grow_h, top = cam.frustum_top + grow_h;
  // Each side plane holds the eye; inside, e.g. for the left one, x n - left z >= 0 in camera coordinates.
  auto side = [&](const Eigen::Vector3d& camera_normal) {
    const Eigen::Vector3d w = (camera_normal.x() * r + camera_normal.y() * u + camera_normal.z() * f).normalized();
    return Plane{w, -w.dot(p)};
  };
  return {side({n, 0.0, -left}), side({-n, 0.0, right}), side({0.0, n, -bottom}), side({0.0, -n, top}),
          Plane{f, -f.dot(p) - n}};
}

bool sphereMeetsFrustum(const std::array<Plane, 5>& planes, const Eigen::Vector3d& c, double radius) {
  return std::all_of(planes.begin(), planes.end(), [&](const Plane& pl) { return pl.n.dot(c) + pl.d >= -radius; });
}

}  // namespace

int cullUnseenGeoms(const mjModel* model, mjvScene& scene, double aspect) {
  if (scene.enabletransform) return 0;
  std::vector<Eigen::Vector3d> sweeps;  // directions shadows are cast in
  for (int i = 0; i < scene.nlight; ++i) {
    const mjvLight& light = scene.lights[i];
    if (!light.castshadow || !scene.flags[mjRND_SHADOW]) continue;
    if (!light.directional) return 0;
    sweeps.push_back(vec(light.dir).normalized());
  }
  // A bounding sphere's radius about the geom's pos, 0 for one that is always drawn. A decoration's size
  // spans it from pos whether pos is its centre (spheres, boxes) or its start (lines, MuJoCo's connectors).
  auto radiusOf = [&](const mjvGeom& g) {
    if (g.type == mjGEOM_PLANE) return 0.0;
    if (g.objtype == mjOBJ_GEOM) return g.objid >= 0 && g.objid < model->ngeom ? model->geom_rbound[g.objid] : 0.0;
    if (g.category != mjCAT_DECOR) return 0.0;
    switch (g.type) {
      case mjGEOM_SPHERE: case mjGEOM_CAPSULE: case mjGEOM_ELLIPSOID: case mjGEOM_CYLINDER: case mjGEOM_BOX:
      case mjGEOM_LINE: case mjGEOM_ARROW:
        return std::sqrt(double(g.size[0]) * g.size[0] + double(g.size[1]) * g.size[1] + double(g.size[2]) * g.size[2]);
      default:
        return 0.0;
    }
  };
  std::vector<double> radii(static_cast<std::size_t>(scene.ngeom));
  double lowest = std::numeric_limits<double>::infinity();  // where every shadow has landed
  for (int i = 0; i < scene.ngeom; ++i) {
    radii[i] = radiusOf(scene.geoms[i]);
    lowest = std::min(lowest, scene.geoms[i].pos[2] - radii[i]);
  }
  const mjvGLCamera cam = mjv_averageCamera(scene.camera, scene.camera + 1);
  const std::array<Plane, 5> planes = frustum(cam, aspect);
  auto seen = [&](const mjvGeom& g, double radius) {
    const Eigen::Vector3d c = vec(g.pos);
    if (sphereMeetsFrustum(planes, c, radius)) return true;
    for (const Eigen::Vector3d& dir : sweeps) {
      if (dir.z() > -1e-3) return true;  // a light from the horizon or below: shadows without end
      const double length = (c.z() + radius - lowest) / -dir.z();
      const double step = std::max(radius, kMinSweepStep);
      const int steps = static_cast<int>(std::ceil(length / step));
      if (steps > kMaxSweepSteps) return true;
      for (int k = 0; k <= steps; ++k) {
        if (sphereMeetsFrustum(planes, c + k * step * dir, radius + 0.5 * step)) return true;
      }
    }
    return false;
  };
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    if (radii[i] <= 0.0 || seen(scene.geoms[i], radii[i])) scene.geoms[kept++] = scene.geoms[i];
  }
  const int removed = scene.ngeom - kept;
  scene.ngeom = kept;
  return removed;
}

}  // namespace coral::render
