#pragma once
// Foot contact sensors: one boolean per foot from the ground's normal force on it, with a threshold and
// hysteresis, as a legged robot's state estimator derives contact from foot force or joint torque.
#include <mujoco/mujoco.h>

#include <array>

#include "messages/messages.hpp"

namespace coral::sensors {

struct ContactSensorOptions {
  double rate = 180.0;       // Hz (paper Sec. V-A: kinematic data at 180 Hz)
  double on_force = 40.0;    // N: contact above this (assumed: about 1/8 of the 300 N weight)
  double off_force = 20.0;   // N: released below this; the band between keeps a chattering foot steady
};

class ContactSensors {
 public:
  ContactSensors(const mjModel* model, ContactSensorOptions options);
  const ContactSensorOptions& options() const { return options_; }
  msg::ContactState sample(const mjModel* model, const mjData* data, double t);

 private:
  ContactSensorOptions options_;
  std::array<int, msg::kLegs> foot_geom_{};
  std::array<bool, msg::kLegs> state_{};
};

}  // namespace coral::sensors
