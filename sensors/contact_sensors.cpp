#include "sensors/contact_sensors.hpp"

#include <stdexcept>
#include <string>

namespace coral::sensors {

ContactSensors::ContactSensors(const mjModel* model, ContactSensorOptions options) : options_(options) {
  for (int f = 0; f < msg::kLegs; ++f) {
    foot_geom_[f] = mj_name2id(model, mjOBJ_GEOM, (std::string(msg::kLegNames[f]) + "_foot").c_str());
    if (foot_geom_[f] < 0) throw std::runtime_error(std::string("robot model has no '") + msg::kLegNames[f] + "_foot' geom");
  }
}

std::array<double, msg::kLegs> ContactSensors::normalForces(const mjModel* model, const mjData* data) const {
  std::array<double, msg::kLegs> force{};
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    for (int f = 0; f < msg::kLegs; ++f) {
      if (c.geom1 != foot_geom_[f] && c.geom2 != foot_geom_[f]) continue;
      mjtNum local[6];
      mj_contactForce(model, data, i, local);  // local[0]: the normal force, >= 0
      force[f] += local[0];
    }
  }
  return force;
}

msg::ContactState ContactSensors::sample(const mjModel* model, const mjData* data, double t) {
  const auto force = normalForces(model, data);
  msg::ContactState s;
  s.t = t;
  for (int f = 0; f < msg::kLegs; ++f) {
    state_[f] = state_[f] ? force[f] > options_.off_force : force[f] > options_.on_force;
    s.contact[f] = state_[f];
  }
  return s;
}

}  // namespace coral::sensors
