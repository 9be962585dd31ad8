#pragma once
// The ground's forces on the four feet, summed over each foot's contacts, from the contacts and contact
// forces mjData holds after mj_step (those of the step's start). Shared by the ground truth and the
// contact sensors.
#include <mujoco/mujoco.h>

#include <array>

namespace coral::sim {

struct FootForce {
  std::array<double, 3> world{};  // N, world frame, acting on the foot
  double normal = 0.0;            // N, along the contact normals (>= 0)
};

// `foot_geoms` are the geom ids of the feet FL, FR, HL, HR.
std::array<FootForce, 4> footForces(const mjModel* model, const mjData* data, const std::array<int, 4>& foot_geoms);

}  // namespace coral::sim
