#include "sensors/contact_sensors.hpp"

#include "sim/foot_contacts.hpp"

#include <stdexcept>
#include <string>

namespace coral::sensors {

ContactSensors::ContactSensors(const mjModel* model, ContactSensorOptions options) : options_(options) {
  for (int f = 0; f < msg::kLegs; ++f) {
    foot_geom_[f] = mj_name2id(model, mjOBJ_GEOM, (std::string(msg::kLegNames[f]) + "_foot").c_str());
    if (foot_geom_[f] < 0) throw std::runtime_error(std::string("robot model has no '") + msg::kLegNames[f] + "_foot' geom");
  }
}

msg::ContactState ContactSensors::sample(const mjModel* model, const mjData* data, double t) {
  const auto force = sim::footForces(model, data, foot_geom_);
  msg::ContactState s;
  s.t = t;
  for (int f = 0; f < msg::kLegs; ++f) {
    state_[f] = state_[f] ? force[f].normal > options_.off_force : force[f].normal > options_.on_force;
    s.contact[f] = state_[f];
  }
  return s;
}

}  // namespace coral::sensors
