#include "sim/foot_contacts.hpp"

namespace coral::sim {

std::array<FootForce, 4> footForces(const mjModel* model, const mjData* data, const std::array<int, 4>& foot_geoms) {
  std::array<FootForce, 4> forces{};
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    for (int f = 0; f < 4; ++f) {
      if (c.geom1 != foot_geoms[f] && c.geom2 != foot_geoms[f]) continue;
      mjtNum local[6];  // in the contact frame: normal, then the two tangents
      mj_contactForce(model, data, i, local);
      // The contact frame's first row is the normal, pointing from geom1 to geom2; the force acts on geom2.
      const double sign = c.geom2 == foot_geoms[f] ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k)
        forces[f].world[k] += sign * (c.frame[k] * local[0] + c.frame[3 + k] * local[1] + c.frame[6 + k] * local[2]);
      forces[f].normal += local[0];
    }
  }
  return forces;
}

}  // namespace coral::sim
