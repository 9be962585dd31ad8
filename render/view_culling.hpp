// Culling of the geoms a frame cannot show before MuJoCo draws them.
//
// MuJoCo 2.2's renderer draws every geom of the scene twice (the shadow map, then the view) and llvmpipe
// pays each draw on the CPU, so a long sequence's world (hundreds of terrain tiles, walls, cars) and its
// paths (thousands of line segments, most of them behind the follow camera) cost a frame even where the
// camera sees a few metres of them. A geom is dropped only when neither it nor
// its shadow can reach the view: its bounding sphere, swept along every shadow-casting directional light
// down to the lowest point of the scene, stays outside the camera's frustum. Such a geom writes no pixel of
// the frame, so the frame is the same without it.
#pragma once

#include <mujoco/mujoco.h>

namespace coral::render {

// Removes from `scene` (keeping the others in order) the geoms that can write no pixel of a frame of
// `aspect` (width / height) seen by the scene's camera: model geoms by their bounding spheres, decorations
// (path lines, markers) by their sizes; planes and other kinds are always kept. With a shadow-casting
// light that is not directional, nothing is removed. Returns how many were removed.
int cullUnseenGeoms(const mjModel* model, mjvScene& scene, double aspect);

}  // namespace coral::render
